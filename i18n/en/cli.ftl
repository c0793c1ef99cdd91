# The command line: --help (keys as src/i18n/help.rs names them; tests/i18n.rs checks that the
# English ones say what the doc comments in src/cli.rs and src/*_cmd.rs say) and its messages.

## --help
about = A command-line tutor for the software rasterization pipeline (GAMES101 A3, tinyrenderer)
arg-time_limit = With --mine: how long your code may run (each check, a render, a trace) before it is stopped, in seconds
arg-lang = The language to speak: en or zh [default: TUTOR_LANG, else the locale's (LC_ALL, LC_MESSAGES, LANG), else en]
cmd-list = List the lessons with their titles and where your own functions stand
cmd-run = Run a lesson (or `all`): print it and write its images and index.html
arg-run-lesson = A lesson by id, number or name (`lesson3`, `3`, `interpolation`), or `all`
arg-run-out = Output folder [default: out/<lesson>]; with `all`, each lesson gets DIR/<lesson> and DIR/index.html lists them [default DIR: out]
arg-run-model = Your own model (OBJ) instead of the lesson's
arg-run-texture = Your own texture (PNG, JPEG) instead of the lesson's
arg-run-height_map = Your own height map (lessons 6 and 7) instead of the lesson's
arg-run-scene = Your own clip-space triangles (lesson 2; the format: the README's section "Your own triangles: the clip-space scene format")
arg-run-size = Image size of the renders, e.g. 640x480 (each side 1 to 8192)
arg-run-mine = Draw the lesson's picture with your functions from learner/, beside the reference's [default output: out/<lesson>-mine]
cmd-explain = Print a lesson's explanation: summary, formulas, steps and what to look at
arg-explain-lesson = A lesson by id, number or name
cmd-check = Run a lesson's checkpoints (or `all`), each pass or fail with expected and actual values
arg-check-lesson = A lesson by id, number or name, or `all`
arg-check-mine = Check your own functions in learner/ instead of the tutor's
cmd-hint = What to do next in a lesson's exercise: how to start, or what your first failing check means
arg-hint-lesson = A lesson by id, number or name
cmd-render = Render one whole frame of the GAMES101 Assignment 3 scene with one shader
arg-render-shader = The fragment shader
arg-render-preset = The scene and constants (the assignment's is the one there is)
arg-render-model = The model [default: DATA/spot_triangulated_good.obj, else assets/sphere.obj]
arg-render-texture = The colour texture of the texture shader [default: DATA/spot_texture.png]
arg-render-height_map = The height map of bump and displacement [default: DATA/hmap.jpg]
arg-render-data = A folder with the assignment's files [default: $TUTOR_GAMES101_DIR]
arg-render-angle = The model's rotation about y, in degrees
arg-render-interp = How attributes are interpolated; the course's reference images are naive
arg-render-size = Image size
arg-render-out = The PNG to write
arg-render-mine = Draw the frame through your own stages from learner/ (the reference's where you have not written one yet)
arg-render-threads = Threads to draw with [default: $TUTOR_THREADS, else every core]; the image is the same for every number. (`--mine` draws on one.)
cmd-trace = One pixel's story: every stage of the frame `render` draws with the same flags, at pixel X (column) Y (row, 0 at the top), with its formula tag and numbers
arg-trace-x = The pixel's column, 0 at the left
arg-trace-y = The pixel's row, 0 at the top (as the written PNG and `tutor diff` count rows)
arg-trace-shader = The fragment shader
arg-trace-preset = The scene and constants (the assignment's is the one there is)
arg-trace-model = The model [default: DATA/spot_triangulated_good.obj, else assets/sphere.obj]
arg-trace-texture = The colour texture of the texture shader [default: DATA/spot_texture.png]
arg-trace-height_map = The height map of bump and displacement [default: DATA/hmap.jpg]
arg-trace-data = A folder with the assignment's files [default: $TUTOR_GAMES101_DIR]
arg-trace-angle = The model's rotation about y, in degrees
arg-trace-interp = How attributes are interpolated; the course's reference images are naive
arg-trace-size = Image size
arg-trace-json = Print the trace as one JSON object instead of text
arg-trace-out = Also write an annotated close-up of the pixel: the frame around it enlarged, the triangles, the pixel centre and the shading vectors
arg-trace-mine = Trace your own stages from learner/ beside the reference's, and name the first stage whose output differs
cmd-raster = Rasterize your own clip-space triangles (JSON; the format: the README's section "Your own triangles: the clip-space scene format") into .npy buffers and annotated images
arg-raster-scene = The scene file
arg-raster-out = Output folder
arg-raster-threads = Threads to draw with [default: $TUTOR_THREADS, else every core]; the files are the same for every number
cmd-diff = Compare two images: PSNR, the share of pixels within a tolerance, the largest difference, and a heat map of where they differ
arg-diff-a = The first image (PNG or JPEG), the reference: its non-black pixels are the covered ones
arg-diff-b = The second image, of the same size
arg-diff-tolerance = A pixel is within the tolerance when no channel differs by more than N (0–255)
arg-diff-out = The heat map to write [default: A_vs_B_diff.png in the current folder, from the file stems]
arg-diff-shift_rows = Also compare B moved one row up and one row down, and report the best of the three (the GAMES101 framework writes its images one row lower)
cmd-watch = Check your own versions of a lesson's functions (in learner/) every time you save one
arg-watch-lesson = A lesson by id, number or name (`lesson3`, `3`, `interpolation`)
arg-watch-once = Run the check once and exit: status 0 if it passed, 1 if not
arg-watch-max_runs = Stop after N checks, the first one included, with the last one's status
flag-help = Print help
flag-version = Print version
cmd-help = Print this message or the help of the given subcommand(s)
heading-usage = Usage:
heading-commands = Commands
heading-command-value = COMMAND
heading-options = Options
heading-arguments = Arguments
help-default = [default: { $value }]
help-values = [possible values: { $values }]

## clap's parse errors (English keeps clap's own words)
clap-unknown-argument = unexpected argument '{ $arg }'
clap-unknown-command = unrecognized subcommand '{ $name }'
clap-invalid-value = invalid value '{ $value }' for '{ $arg }' [possible values: { $values }]
clap-value-validation = invalid value '{ $value }' for '{ $arg }': { $why }
clap-missing-argument = the following required arguments were not provided: { $arg }
clap-conflict = the argument '{ $arg }' cannot be used here
clap-repeated = the argument '{ $arg }' was given more than once or with too many values
clap-more-info = For more information, try '--help'.

## tutor list
list-lesson = lesson
list-name = name
list-title = title
list-yours = yours (learner/)
list-footer = `tutor check lessonN --mine` checks your functions and updates the last column.
state-not-started = not started
state-failing = failing
state-failing-count = failing { $passed }/{ $total }
state-passing = passing
state-not-compiling = does not compile

unknown-lesson =
    no lesson '{ $key }'; the lessons are:
    { $lessons }
    name one by id, number or name, e.g. `tutor run lesson3`, `tutor run 3` or `tutor run interpolation`

## tutor run, check, render, raster
run-contents = The course's contents, linking every lesson: { $page }
run-done = { $lesson } done in { $seconds } s; open { $page }
check-pass = PASS
check-fail = FAIL
check-input = input:
check-expected = expected:
check-actual = actual:
check-hint = hint:
check-total = { $passed } passed, { $failed } failed
check-picture-stuck = picture: not drawn, since your code did not return
check-picture = picture: { $path } (yours | reference | difference)
check-picture-not-written = picture: not written ({ $why })
render-wrote = wrote         { $path }
raster-wrote = wrote { $path }
