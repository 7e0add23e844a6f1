#!/usr/bin/env bash
# Regenerates the study reports of docs/theory.md §8 into docs/results/ (or the folder in $1),
# with the tool already built in build/.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/results}"
T=./build/tvsolve
G=(--a1 0.7 --a2 0.3 --out "$out")
$T study order --problem rotation2x2 "${G[@]}"
$T study order --problem random-smooth --set m=3 --set n=5 --set seed=1 "${G[@]}" --name study-order-random-smooth-3x5
$T study order --problem paper-linear --tf 4 --window 1,4 "${G[@]}" --name study-order-paper-linear-well-conditioned
$T study order --problem paper-linear --tf 10 --window 1,10 "${G[@]}" --name study-order-paper-linear-steady-state
$T study order --problem rotation2x2 --noise constant:200 "${G[@]}" --name study-order-rotation2x2-constant200
$T study noise --problem rotation2x2 --noise-template 'constant:{}' --magnitude-min 2 --ratio 10 --count 8 "${G[@]}" --name study-noise-constant-rotation2x2
$T study noise --problem random-smooth --set m=2 --set n=3 --set seed=5 --noise-template 'constant:{}' --magnitude-min 2 --ratio 10 --count 8 "${G[@]}" --name study-noise-constant-random-smooth-2x3
$T study noise --problem rotation2x2 --noise-template 'linear:{},0' --magnitude-min 2 --ratio 10 --count 5 "${G[@]}" --name study-noise-linear-rotation2x2
$T study noise --problem random-smooth --set m=3 --set n=5 --set seed=1 --noise-template 'uniform:0,{}' --magnitude-min 0.2 --ratio 10 --count 5 --seeds 100 "${G[@]}" --name study-noise-uniform-random-smooth-3x5
# The injection conventions (docs/noise.md): the constant-noise sweep and the linear-noise order
# under each.
for inj in raw squared; do
  $T study noise --problem rotation2x2 --noise-template 'constant:{}' --magnitude-min 2 --ratio 10 --count 8 --injection "$inj" "${G[@]}" --name "study-noise-constant-rotation2x2-$inj"
done
for inj in scaled raw squared; do
  $T study order --problem rotation2x2 --noise linear:200,0 --injection "$inj" "${G[@]}" --name "study-order-rotation2x2-linear200-$inj"
done
# The problem zoo's matrix equations (docs/zoo.md).
$T study order --problem matrix-inverse --set family=random --set n=5 "${G[@]}" --name study-order-matrix-inverse-random-5
$T study order --problem sylvester "${G[@]}" --name study-order-sylvester-3x2
echo "studies written to $out/"
