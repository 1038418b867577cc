#!/bin/sh
# capture-osgviewer.sh OSGVIEWER SCENE OUT.png
#
# Runs Debian's osgviewer on SCENE in a 512x512 window on a private Xvfb screen (xvfb-run, package xvfb),
# waits until the window shows more than its clear colour, captures the screen (xwd, x11-apps; convert,
# imagemagick) and writes OUT.png. Exit status 77 where Xvfb cannot start here, 1 where osgviewer showed
# nothing within 60 s or stopped, 0 with OUT.png written.
set -u
viewer=$1 scene=$2 out=$3

if ! xvfb-run -a -s "-screen 0 640x640x24" true >/dev/null 2>&1; then
    echo "capture-osgviewer: Xvfb cannot start here (xvfb-run -a true failed)"
    exit 77
fi

exec xvfb-run -a -s "-screen 0 640x640x24" sh -c '
    viewer=$1 scene=$2 out=$3
    log="$out.log"
    "$viewer" --window 0 0 512 512 "$scene" >"$log" 2>&1 &
    pid=$!
    shown=0
    for second in $(seq 1 60); do
        sleep 1
        if ! kill -0 "$pid" 2>/dev/null; then
            echo "capture-osgviewer: osgviewer stopped after $second s:"; cat "$log"; exit 1
        fi
        xwd -root -silent | convert xwd:- -crop 512x512+0+0 +repage "$out" 2>/dev/null || continue
        # The clear colour alone is one colour; a drawn scene has many.
        colours=$(convert "$out" -format %k info: 2>/dev/null || echo 0)
        if [ "$colours" -gt 64 ]; then
            shown=$second
            break
        fi
    done
    if [ "$shown" -eq 0 ]; then
        kill "$pid" 2>/dev/null
        echo "capture-osgviewer: nothing but the clear colour after 60 s"; cat "$log"; exit 1
    fi
    # A few more frames (animation, lazily compiled variants), then the picture that is checked.
    sleep 2
    xwd -root -silent | convert xwd:- -crop 512x512+0+0 +repage "$out"
    status=$?
    kill "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    echo "capture-osgviewer: $scene shown after $shown s"
    exit $status
' capture "$viewer" "$scene" "$out"
