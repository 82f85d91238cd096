# nearest.awk: each particle of a periodic 2D snapshot with the distance to its nearest neighbour (minimum image).
# Usage: awk -v L=24 -f tools/nearest.awk clump2d_after.dat   (x y per line, box [0, L)^2)
# Prints x y d per particle; used by docs/gp/clump.gp to colour clumped particles.  O(N^2).
BEGIN { if (L == "") L = 24 }
NF >= 2 && $1 !~ /^#/ { n++; x[n] = $1; y[n] = $2 }
END {
  for (i = 1; i <= n; i++) {
    best = L
    for (j = 1; j <= n; j++) {
      if (j == i) continue
      dx = x[i] - x[j]; dy = y[i] - y[j]
      dx -= L * int(dx / L + (dx >= 0 ? 0.5 : -0.5))
      dy -= L * int(dy / L + (dy >= 0 ? 0.5 : -0.5))
      d = sqrt(dx * dx + dy * dy)
      if (d < best) best = d
    }
    printf "%.6f %.6f %.6f\n", x[i], y[i], best
  }
}
