# Sourced by the Xvfb tests: starts one Xvfb for this run (llvmpipe for GLX), exports its
# DISPLAY and stops it on exit. Needs $outdir.
export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
rm -f "$outdir/display"
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$outdir/display" 2>"$outdir/xvfb.log" &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
for _ in $(seq 50); do [[ -s "$outdir/display" ]] && break; sleep 0.1; done
[[ -s "$outdir/display" ]] || { echo "Xvfb did not start:"; cat "$outdir/xvfb.log"; exit 1; }
export DISPLAY=":$(cat "$outdir/display")"
