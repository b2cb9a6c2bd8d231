#!/usr/bin/env bash
# The repository stands alone: no file points to documents outside it (a user's clone has only
# the repository) or to the issue tracker; the facts themselves live in docs/ and the comments.
set -uo pipefail
cd "$1"
pattern='\.\./shared|DESIGN\.md|prior_art\.md|robot_facts(\.md)?|toolchain\.md|mujoco_grasping\.md|slurm\.md|\(issue [0-9]|\bissue [0-9]+[:)]'
hits="$(grep -rnE "$pattern" --exclude-dir=build --exclude-dir=.git --exclude-dir=out \
  --exclude=standalone_test.sh . || true)"
if [ -n "$hits" ]; then
  echo "files that point outside the repository:"
  echo "$hits"
  exit 1
fi
echo "no file points outside the repository"
