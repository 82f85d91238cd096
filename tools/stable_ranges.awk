# stable_ranges.awk: from sphstab-map --map kernel CSV rows (any number of strains, concatenated),
# print for each kernel the h/dx ranges that are not unstable at any of the strains.  "Not
# unstable" is any verdict but "unstable": stable, marginal, or "unstable-dt" (unstable only at
# the map's time step, stable for dt <= dt_max), so the ranges do not depend on --cfl.  Any
# dimension: the columns used (kernel 3, h/dx 9, verdict 12) are the same in 2D/3D.
# Usage: (sphstab-map --map kernel --at-strain -0.01 --format csv;
#         sphstab-map --map kernel --at-strain 0.01 --format csv) | awk -f tools/stable_ranges.awk
BEGIN { FS = "," }
$1 == "map" { nfile++; next }
$1 == "kernel" {
  h = sprintf("%.4g", $9 + 0); key = $3 SUBSEP h
  cnt[key]++; if ($12 != "unstable") good[key]++
  if (!($3 in seen)) { seen[$3] = 1; order[++nk] = $3 }
  if (!(h in hseen)) { hseen[h] = 1; hv[++nh] = h }
}
END {
  for (i = 1; i <= nk; i++) {
    k = order[i]; out = ""; start = ""; prev = ""
    for (j = 1; j <= nh; j++) {
      key = k SUBSEP hv[j]; ok = (cnt[key] == nfile && good[key] == nfile)
      if (ok && start == "") start = hv[j]
      if (!ok && start != "") { out = out " " (start == prev ? start : start "-" prev); start = "" }
      prev = hv[j]
    }
    if (start != "") out = out " " (start == prev ? start : start "-" prev)
    printf "%-12s%s\n", k, out == "" ? " none" : out
  }
}
