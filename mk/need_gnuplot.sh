#!/bin/sh
# need_gnuplot.sh: make sure gnuplot runs: installs Debian's gnuplot-nox with apt-get when it is
# missing and this runs as root, else names the command and fails.  Used by mk/figures.sh and
# mk/figures_sim.sh.
command -v gnuplot > /dev/null 2>&1 && exit 0
if [ "$(id -u)" = 0 ] && command -v apt-get > /dev/null 2>&1; then
  echo "figures: installing gnuplot-nox" >&2
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends gnuplot-nox >&2 ||
    { apt-get update >&2 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends gnuplot-nox >&2; }
  command -v gnuplot > /dev/null 2>&1 && exit 0
fi
echo "figures: gnuplot is missing; run as root: apt-get install gnuplot-nox" >&2
exit 1
