# Sourced by the scripts that make a build tree: Ninja where it is installed (install-deps.sh
# installs it). It starts a target's compilations while the layers it depends on are still
# linking, where Make waits for them: the ASan build took 618 s with Ninja against 744 s with
# Make on 2 cores (docs/reliability.md). A tree keeps the generator it was made with, and a
# CMAKE_GENERATOR already set wins.
if [ -z "${CMAKE_GENERATOR:-}" ] && command -v ninja > /dev/null; then
  export CMAKE_GENERATOR=Ninja
fi
