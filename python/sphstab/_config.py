"""_config.py: what `make install` records for the installed package (the source tree's copy records nothing).

LIBRARY is the absolute path of the libsphstab.so.2 that the same install
put in LIBDIR; mk/bindings_install.sh writes it into the installed copy of
this file.  None: look in the build tree and the loader's path (_lib.py).
"""
LIBRARY = None
