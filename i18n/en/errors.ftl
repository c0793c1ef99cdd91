# The library's errors (src/error.rs) and the command line's own (src/cli.rs, src/*_cmd.rs,
# src/report/contents.rs). Placeholders hold paths, numbers and what the system said.
error-prefix = error:
error-read = cannot read { $path }: { $cause }
error-write = cannot write { $path }: { $cause } (check that the folder exists and can be written, or choose another with --out)
error-obj = { $path }{ $line }: { $what }
error-image = { $path } is not a readable image: { $what }
error-scene = { $path }: { $what }
error-missing = { $path } has no { $what }; { $hint }
error-budget = { $what } is over the memory budget of { $budget }; { $advice }
error-time-limit = '{ $value }' is not a time limit; give seconds between 0 and 3600, e.g. --time-limit 30
error-size = '{ $value }' is not WxH; write e.g. 640x480
error-lesson-could-not-run = { $lesson } could not run
error-coordinate = { $name } must be a whole number of pixels ({ $what }), not '{ $typed }'; e.g. `tutor trace 350 300 --shader phong`
error-coordinate-column = a column, 0 at the left
error-coordinate-row = a row, 0 at the top
error-closeup-not-written = the close-up was not written
error-image-not-written = the image was not written
error-diff-read = cannot read { $path }: { $cause }; check the path
error-diff-not-image = { $path } is not a readable image ({ $what }); tutor diff reads PNG and JPEG files
error-diff-not-png = the heat map is a PNG: name it with .png, e.g. -o { $suggestion }
error-diff-same-file = -o { $path } is one of the inputs; choose another name for the heat map
error-diff-sizes = { $a } is { $aw }x{ $ah } but { $b } is { $bw }x{ $bh }; tutor diff compares images of the same size (render both with the same --size)
error-claim-contents = the course's contents (from `tutor run all`)
error-claim-page = { $other }'s page
error-claim-contents-advice = `tutor run all` writes the course's contents there; choose another folder with --out
error-claim-page-advice = { $id }'s page would overwrite it; give { $id } a folder of its own, e.g. --out { $suggestion }
error-claim = { $page } is { $theirs }: { $what }
# An input given to a lesson that does not read it (src/lesson.rs).
error-unread-input = { $lesson } does not use { $flag } (it reads only { $reads }); leave { $flag } out, or give it to a lesson that uses it: { $users }
note-unread-input = note: { $lesson } does not use { $flag }; it runs with its own input
list-and = { $rest } and { $last }
# What is wrong inside an OBJ file (src/mesh.rs), after "path:line: ".
obj-no-faces = no faces (f lines) found; a model needs at least one triangle
obj-no-uvs = texture coordinates (vt lines)
obj-no-uvs-hint = { $lesson } needs a model with uvs, e.g. assets/sphere.obj
obj-face-too-short = a face needs at least { $least } vertices, found { $found }
obj-element-too-short = an element needs at least { $least } vertices, found { $found }
obj-index-not-a-number = face index '{ $corner }' is not a number
obj-index-out-of-range = face index { $idx } refers to { $kind } { $resolved }, but only { $count } { $kind } lines come before it
obj-too-few-numbers = '{ $tag }' needs { $need } numbers, found { $found }
obj-non-finite = '{ $tag }' has a non-finite number '{ $word }'; every coordinate must be finite
obj-not-a-number = '{ $tag }' has '{ $word }', which is not a number
# What is wrong inside a scene file (src/scene_file.rs), after "path: ".
scene-not-utf8 = not UTF-8 text; a scene file is JSON
scene-not-json = not valid scene JSON: { $cause }
scene-missing-side = missing "{ $name }" (a whole number of pixels)
scene-side-range = "{ $name }" is { $value }; it must be 1 to 8192 pixels
scene-smaller-size = give a smaller "width" and "height"
scene-missing-triangles = missing "triangles": a list of [v0, v1, v2]
scene-bad-triangle = triangle { $t }: { $cause } (write [{"{"}"clip": [x, y, z, w], "attr": [..]{"}"}, {"{"}..{"}"}, {"{"}..{"}"}])
scene-not-three = triangle { $t } has { $found } vertices; it needs exactly 3
scene-clip-length = triangle { $t }, vertex { $k }: "clip" needs 4 numbers [x, y, z, w], found { $found }
scene-attr-length = triangle { $t }, vertex { $k }: "attr" holds at most 4 numbers, found { $found }
scene-not-f32 = triangle { $t }, vertex { $k }: "{ $what }"[{ $i }] = { $x } is not a finite 32-bit float (|x| must be below 3.4e38)
# The memory budgets (src/budget.rs): "{ what } is over the memory budget of { budget }; { advice }".
error-size-range = size { $w }x{ $h } is out of range: each side must be 1 to { $max } pixels, e.g. --size 640x480
budget-pixels = { $w }x{ $h } = { $n } pixels
budget-pixels-limit = { $limit } pixels ({ $size }) { $per }
budget-per-image = per image
budget-per-frame = per frame of tutor render
budget-smaller-size = use a smaller --size, e.g. 4096x4096
budget-smaller-frame = use a smaller --size, e.g. 7680x4320
budget-texels = { $path }: { $w }x{ $h } = { $n } texels
budget-texels-limit = { $limit } texels (4096x4096) per image read
budget-scale-down = scale it down first
budget-triangles = { $path }: { $n } triangles
budget-triangles-limit = { $limit } triangles
budget-decimate = decimate the model or split the scene
budget-bytes = { $path }: { $n } bytes
budget-bytes-limit = { $mib } MiB per { $kind }
budget-kind-model = model
budget-kind-scene = scene file
budget-smaller-file = use a smaller file
error-output-is-folder = a folder has the output's name
