#!/bin/sh
# The committed chart certificates (issue 11), made by these commands from the repository root
# with a release build (`cargo build --release`); `tests/chart_certificates.rs` re-verifies them.
set -e
H=${HOPFCERT:-target/release/hopfcert}
# (tau, alpha) stability chart of the UAV octahedron (distributed memory window tau)
$H chart examples/uav_octahedron.toml --x tau=1/4:3:11 --y alpha=0:9:12 --depth 2 \
  -o certificates/chart_uav_tau_alpha.json --plot certificates/chart_uav_tau_alpha.svg \
  --plot certificates/chart_uav_tau_alpha.png \
  --csv certificates/chart_uav_tau_alpha.csv
# (tau1, alpha) stability chart of the chartist markets (chartists' trend delay tau1)
$H chart examples/markets_chartists.toml --x tau1=5:40:8 --y alpha=0:1/5:8 --depth 2 \
  -o certificates/chart_chartists_tau1_alpha.json --plot certificates/chart_chartists_tau1_alpha.svg \
  --plot certificates/chart_chartists_tau1_alpha.png \
  --csv certificates/chart_chartists_tau1_alpha.csv
# The appendix's momentum-markets figures in the (gamma, tau1) plane (tau2 = 60), on a coarse
# window 0.1 <= gamma <= 0.9, 0 <= tau1 <= 0.6 (the appendix goes to tau1 = 60) so that
# tests/chart_certificates.rs re-verifies each in seconds in the debug profile:
# the first-Hopf surface (alpha-hat per cell, with its component and n)
$H chart examples/markets_momentum.toml --x gamma=1/10:9/10:4 --y tau1=0:3/5:4 --what first-hopf \
  --depth 1 -o certificates/chart_momentum_first_hopf.json \
  --plot certificates/chart_momentum_first_hopf.svg \
  --plot certificates/chart_momentum_first_hopf.png --csv certificates/chart_momentum_first_hopf.csv
# the critical surfaces alpha_{n,1}, n <= 3, of V1 (one Krawczyk box per n and leaf)
$H chart examples/markets_momentum.toml --x gamma=1/10:9/10:8 --y tau1=0:3/5:8 --component V1 \
  --what surfaces --n-max 3 --depth 2 -o certificates/chart_momentum_surfaces.json \
  --plot certificates/chart_momentum_surfaces.svg \
  --plot certificates/chart_momentum_surfaces.png --csv certificates/chart_momentum_surfaces.csv
# the primary double-Hopf curves of V1 among n <= 3, with beta2/beta1 on every box
$H chart examples/markets_momentum.toml --x gamma=1/10:9/10:8 --y tau1=0:3/5:4 --component V1 \
  --what double-hopf --n-max 3 --depth 8 -o certificates/chart_momentum_double_hopf.json \
  --plot certificates/chart_momentum_double_hopf.svg \
  --plot certificates/chart_momentum_double_hopf.png --csv certificates/chart_momentum_double_hopf.csv
# The appendix's window for the critical surfaces alpha_{n,1}, n = 1..5 (0 <= gamma < 1,
# 0 <= tau1 <= tau2 = 60): boundary leaves where the surfaces move too fast for a depth-2 leaf.
$H chart examples/markets_momentum.toml --x gamma=0:19/20:12 --y tau1=0:60:24 --component V1 \
  --what surfaces --n-max 5 --depth 2 -o certificates/chart_momentum_surfaces_appendix.json \
  --plot certificates/chart_momentum_surfaces_appendix.svg \
  --plot certificates/chart_momentum_surfaces_appendix.png \
  --csv certificates/chart_momentum_surfaces_appendix.csv
