import sphstab
sc = sphstab.Scene(kernel="cubic", dim=2, density="summation", h=1.3)  # the paper's scene on the square lattice
sc.set_material(1.01 * sc.density, 1.0)  # rho0 = 1.01 rho: strain -0.01, in tension
(verdict, dt_max), (theta, rate) = sc.stability(), sc.max_growth()  # the fastest mode over the Brillouin zone
print(f"criterion:{sc.criterion(): .6E}\nverdict: {verdict}\ndt_max:{dt_max: .6E}")
print(f"fastest mode:{theta[0]: .6E}{theta[1]: .6E}\ngrowth rate:{rate: .6E}")
