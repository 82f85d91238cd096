import sphstab
sc = sphstab.Scene(kernel="cubic", h=1.3)  # the paper's scene in tension (sphstab_params_init), h = 1.3 dx
(verdict, dt_max), (theta, rate) = sc.stability(), sc.max_growth()
print(f"criterion T*sum W''(odd) = {sc.criterion():.6g}\nverdict: {'unstable for every dt' if verdict == sphstab.Verdict.UNSTABLE else verdict}")
print(f"dt_max = {dt_max:.6g}, fastest mode theta = {theta:.6f} with growth rate {rate:.6g} per unit time")
