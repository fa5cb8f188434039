#!/usr/bin/env bash
# Installs what csgray needs on Debian 12 (only what is missing), then configures and builds
# into build/. Safe to run again: a second run only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config
  libembree-dev libtbb-dev   # cpu_reference: Embree 3 user geometry, TBB tiles
  libcli11-dev               # cli: argument parsing
  libpng-dev                 # core: PNG output
  libdeflate-dev             # core: the PNG encoder's deflate (frame_io.cpp)
  nlohmann-json3-dev         # cli: bench --json; native JSON scenes
  libgtest-dev               # tests
  glslang-tools              # tests: the shared kernel must compile as GLSL
  libepoxy-dev libegl-dev    # gpu_renderer: GL/EGL entry points (libepoxy), EGL headers
  libgl1-mesa-dri libegl-mesa0  # gpu_renderer: Mesa's llvmpipe and its EGL, so the GPU tests run without a GPU
  libglfw3-dev libglx-mesa0  # csgray view: the GLFW window and Mesa's GLX behind it
  xvfb xauth                 # tests: the viewer runs under xvfb-run
  openscad                   # .scad input runs the real openscad; its tests and examples need it
  libzip-dev libpugixml-dev  # importers/freecad: the .FCStd zip and its Document.xml; geometry: 3MF packages
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev libocct-data-exchange-dev
                             # importers/freecad: PartShapeN.brp BReps read and tessellated by OpenCASCADE
  freecad-python3            # tests: freecadcmd builds the .FCStd fixtures and opens converted files
  libpolyclipping-dev        # geometry: OpenSCAD's 2D operations (Clipper 6.4)
  libglu1-mesa-dev           # geometry: GLU's tessellator fills the extrusions' caps
  libqhull-dev               # geometry: hull() and minkowski() convex hulls (qhull's reentrant libqhull_r)
  libxml2-dev                # geometry: SVG import read with the XML reader OpenSCAD's libsvg uses
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev  # ground_truth: exact CGAL booleans
  libvtk9-dev                # ground_truth: .vtp mesh export through VTK's IOXML
  clang libclang-rt-14-dev   # fuzz/: libFuzzer targets
  chromium                   # tests: compare's HTML report opened headless
  povray                     # tests: the .pov writer's output rendered by the real POV-Ray
  python3                    # tools/check_skips.py: CI's check that no test skipped
  libfreetype-dev libharfbuzz-dev libfontconfig-dev  # geometry/text_2d: text() outlines as openscad shapes them
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "bootstrap: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# Two jobs: the CI machine and the reference machine have 2 cores.
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
