# 库的错误（src/error.rs）和命令行自己的错误。占位符是路径、数字和系统给出的原因。
error-prefix = 错误：
error-read = 无法读取 { $path }：{ $cause }
error-write = 无法写入 { $path }：{ $cause }（请检查文件夹是否存在且可写，或用 --out 另选一个）
error-obj = { $path }{ $line }：{ $what }
error-image = { $path } 不是可读取的图片：{ $what }
error-scene = { $path }：{ $what }
error-missing = { $path } 没有{ $what }；{ $hint }
error-budget = { $what } 超出了 { $budget } 的内存预算；{ $advice }
error-time-limit = '{ $value }' 不是有效的时间限制；请给出 0 到 3600 之间的秒数，如 --time-limit 30
error-size = '{ $value }' 不是 WxH 格式；请写成如 640x480
error-lesson-could-not-run = { $lesson } 无法运行
error-coordinate = { $name } 必须是整数个像素（{ $what }），而不是 '{ $typed }'；例如 `tutor trace 350 300 --shader phong`
error-coordinate-column = 列，左端为 0
error-coordinate-row = 行，顶端为 0
error-closeup-not-written = 特写图没有写出
error-image-not-written = 图片没有写出
error-diff-read = 无法读取 { $path }：{ $cause }；请检查路径
error-diff-not-image = { $path } 不是可读取的图片（{ $what }）；tutor diff 读取 PNG 和 JPEG 文件
error-diff-not-png = 热力图是 PNG：请用 .png 命名，如 -o { $suggestion }
error-diff-same-file = -o { $path } 是输入之一；请为热力图另取一个名字
error-diff-sizes = { $a } 是 { $aw }x{ $ah }，而 { $b } 是 { $bw }x{ $bh }；tutor diff 只比较尺寸相同的图片（用同样的 --size 渲染两者）
error-claim-contents = 课程目录（由 `tutor run all` 写出）
error-claim-page = { $other } 的页面
error-claim-contents-advice = `tutor run all` 会在那里写课程目录；请用 --out 另选一个文件夹
error-claim-page-advice = { $id } 的页面会覆盖它；请给 { $id } 单独一个文件夹，如 --out { $suggestion }
error-claim = { $page } 是{ $theirs }：{ $what }
# 给了某课不读取的输入（src/lesson.rs）。
error-unread-input = { $lesson } 不使用 { $flag }（它只读取 { $reads }）；去掉 { $flag }，或把它交给使用它的课：{ $users }
note-unread-input = 注意：{ $lesson } 不使用 { $flag }；它用自己的输入运行
list-and = { $rest } 和 { $last }
# What is wrong inside an OBJ file (src/mesh.rs), after "path:line: ".
obj-no-faces = 没有找到面（f 行）；模型至少需要一个三角形
obj-no-uvs = 纹理坐标（vt 行）
obj-no-uvs-hint = { $lesson } 需要带 uv 的模型，例如 assets/sphere.obj
obj-face-too-short = 一个面至少需要 { $least } 个顶点，这里只有 { $found } 个
obj-element-too-short = 一个图元至少需要 { $least } 个顶点，这里只有 { $found } 个
obj-index-not-a-number = 面索引 '{ $corner }' 不是数字
obj-index-out-of-range = 面索引 { $idx } 指向第 { $resolved } 个 { $kind }，但它之前只有 { $count } 行 { $kind }
obj-too-few-numbers = '{ $tag }' 需要 { $need } 个数，这里只有 { $found } 个
obj-non-finite = '{ $tag }' 含有非有限数 '{ $word }'；每个坐标都必须是有限数
obj-not-a-number = '{ $tag }' 含有 '{ $word }'，它不是数字
# What is wrong inside a scene file (src/scene_file.rs), after "path: ".
scene-not-utf8 = 不是 UTF-8 文本；场景文件是 JSON
scene-not-json = 不是有效的场景 JSON：{ $cause }
scene-missing-side = 缺少 "{ $name }"（以像素计的整数）
scene-side-range = "{ $name }" 是 { $value }；它必须在 1 到 8192 像素之间
scene-smaller-size = 请给出更小的 "width" 和 "height"
scene-missing-triangles = 缺少 "triangles"：由三角形 [v0, v1, v2] 组成的列表
scene-bad-triangle = 三角形 { $t }：{ $cause }（请写成 [{"{"}"clip": [x, y, z, w], "attr": [..]{"}"}, {"{"}..{"}"}, {"{"}..{"}"}]）
scene-not-three = 三角形 { $t } 有 { $found } 个顶点；它必须恰好有 3 个
scene-clip-length = 三角形 { $t } 的顶点 { $k }："clip" 需要 4 个数 [x, y, z, w]，这里有 { $found } 个
scene-attr-length = 三角形 { $t } 的顶点 { $k }："attr" 最多 4 个数，这里有 { $found } 个
scene-not-f32 = 三角形 { $t } 的顶点 { $k }："{ $what }"[{ $i }] = { $x } 不是有限的 32 位浮点数（|x| 必须小于 3.4e38）
# The memory budgets (src/budget.rs): "{ what } is over the memory budget of { budget }; { advice }".
error-size-range = 尺寸 { $w }x{ $h } 超出范围：每条边必须是 1 到 { $max } 像素，例如 --size 640x480
budget-pixels = { $w }x{ $h } = { $n } 个像素
budget-pixels-limit = { $per } { $limit } 个像素（{ $size }）
budget-per-image = 每幅图像
budget-per-frame = tutor render 每帧
budget-smaller-size = 请用更小的 --size，例如 4096x4096
budget-smaller-frame = 请用更小的 --size，例如 7680x4320
budget-texels = { $path }：{ $w }x{ $h } = { $n } 个纹素
budget-texels-limit = 每幅读入的图像 { $limit } 个纹素（4096x4096）
budget-scale-down = 请先把它缩小
budget-triangles = { $path }：{ $n } 个三角形
budget-triangles-limit = { $limit } 个三角形
budget-decimate = 请简化模型或拆分场景
budget-bytes = { $path }：{ $n } 字节
budget-bytes-limit = 每个{ $kind } { $mib } MiB
budget-kind-model = 模型
budget-kind-scene = 场景文件
budget-smaller-file = 请用更小的文件
error-output-is-folder = 有一个文件夹与输出文件同名
