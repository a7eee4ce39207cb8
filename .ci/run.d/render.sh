# Rendering needs Mesa's software OpenGL: OSMesa for offscreen frames without an X server, and
# Xvfb + llvmpipe for the window test. Idempotent; sourced by .ci/run.
if ! { [ -e /usr/lib/x86_64-linux-gnu/libOSMesa.so.8 ] && command -v Xvfb >/dev/null 2>&1 \
        && [ -e /usr/lib/x86_64-linux-gnu/dri/swrast_dri.so ]; }; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update
    apt-get install -y libosmesa6 xvfb libgl1-mesa-dri libglx-mesa0 xauth
fi
