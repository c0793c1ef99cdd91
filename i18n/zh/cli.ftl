# 命令行：--help（键名由 src/i18n/help.rs 给出）和命令行自己的消息。

## --help
about = 软件光栅化管线的命令行教程（GAMES101 作业 3，tinyrenderer）
arg-time_limit = 配合 --mine：你的代码（每项检查、一次渲染、一次追踪）最多运行多少秒，超时即停止
arg-lang = 使用的语言：en 或 zh [默认：TUTOR_LANG，否则取区域设置（LC_ALL、LC_MESSAGES、LANG），否则 en]
cmd-list = 列出各课及其标题，以及你自己的函数进展如何
cmd-run = 运行一课（或 `all`）：打印讲解，并写出图片和 index.html
arg-run-lesson = 课的编号、序号或名字（`lesson3`、`3`、`interpolation`），或 `all`
arg-run-out = 输出文件夹 [默认：out/<lesson>]；用 `all` 时每课写到 DIR/<lesson>，DIR/index.html 列出各课 [默认 DIR：out]
arg-run-model = 用你自己的模型（OBJ）代替本课的模型
arg-run-texture = 用你自己的纹理（PNG、JPEG）代替本课的纹理
arg-run-height_map = 用你自己的高度图（第 6、7 课）代替本课的高度图
arg-run-scene = 你自己的裁剪空间三角形（第 2 课；格式见 README 的 “Your own triangles: the clip-space scene format” 一节）
arg-run-size = 渲染图的尺寸，如 640x480（每边 1 到 8192）
arg-run-mine = 用你在 learner/ 中写的函数画出本课的图，放在参考实现的旁边 [默认输出：out/<lesson>-mine]
cmd-explain = 打印一课的讲解：概要、公式、步骤和要看什么
arg-explain-lesson = 课的编号、序号或名字
cmd-check = 运行一课（或 `all`）的检查点，每项给出通过或失败，以及期望值和实际值
arg-check-lesson = 课的编号、序号或名字，或 `all`
arg-check-mine = 检查你在 learner/ 中写的函数，而不是教程自带的
cmd-hint = 一课的练习下一步该做什么：如何开始，或你第一个失败的检查意味着什么
arg-hint-lesson = 课的编号、序号或名字
cmd-render = 用一种着色器渲染 GAMES101 作业 3 场景的完整一帧
arg-render-shader = 片元着色器
arg-render-preset = 场景和常数（只有作业的那一套）
arg-render-model = 模型 [默认：DATA/spot_triangulated_good.obj，否则 assets/sphere.obj]
arg-render-texture = texture 着色器的颜色纹理 [默认：DATA/spot_texture.png]
arg-render-height_map = 凹凸贴图和位移贴图的高度图 [默认：DATA/hmap.jpg]
arg-render-data = 存放作业文件的文件夹 [默认：$TUTOR_GAMES101_DIR]
arg-render-angle = 模型绕 y 轴的旋转角，单位为度
arg-render-interp = 属性的插值方式；课程的参考图用的是 naive（不做透视校正）
arg-render-size = 图像尺寸
arg-render-out = 要写出的 PNG
arg-render-mine = 用你在 learner/ 中写的各阶段画这一帧（还没写的阶段用参考实现）
arg-render-threads = 绘制用的线程数 [默认：$TUTOR_THREADS，否则用全部核心]；线程数不同，图像也完全相同。（`--mine` 只用一个线程。）
cmd-trace = 一个像素的经历：在像素 X（列）Y（行，顶端为 0）处，列出 `render` 用同样参数画这一帧时的每个阶段，附公式编号和数值
arg-trace-x = 像素的列，左端为 0
arg-trace-y = 像素的行，顶端为 0（与写出的 PNG 和 `tutor diff` 的行号一致）
arg-trace-shader = 片元着色器
arg-trace-preset = 场景和常数（只有作业的那一套）
arg-trace-model = 模型 [默认：DATA/spot_triangulated_good.obj，否则 assets/sphere.obj]
arg-trace-texture = texture 着色器的颜色纹理 [默认：DATA/spot_texture.png]
arg-trace-height_map = 凹凸贴图和位移贴图的高度图 [默认：DATA/hmap.jpg]
arg-trace-data = 存放作业文件的文件夹 [默认：$TUTOR_GAMES101_DIR]
arg-trace-angle = 模型绕 y 轴的旋转角，单位为度
arg-trace-interp = 属性的插值方式；课程的参考图用的是 naive（不做透视校正）
arg-trace-size = 图像尺寸
arg-trace-json = 以一个 JSON 对象而不是文本打印追踪结果
arg-trace-out = 另外写出该像素的带标注特写：放大的周围画面、三角形、像素中心和着色向量
arg-trace-mine = 把你在 learner/ 中写的各阶段与参考实现并排追踪，并指出第一个输出不同的阶段
cmd-raster = 把你自己的裁剪空间三角形（JSON；格式见 README 的 “Your own triangles: the clip-space scene format” 一节）光栅化为 .npy 缓冲和带标注的图片
arg-raster-scene = 场景文件
arg-raster-out = 输出文件夹
arg-raster-threads = 绘制用的线程数 [默认：$TUTOR_THREADS，否则用全部核心]；线程数不同，写出的文件也完全相同
cmd-diff = 比较两张图片：PSNR、在容差之内的像素比例、最大差值，以及差异所在的热力图
arg-diff-a = 第一张图片（PNG 或 JPEG），作为参考：它的非黑像素就是被覆盖的像素
arg-diff-b = 第二张图片，尺寸相同
arg-diff-tolerance = 一个像素的每个通道相差都不超过 N（0–255）时，算作在容差之内
arg-diff-out = 要写出的热力图 [默认：当前文件夹中的 A_vs_B_diff.png，取自两个文件名]
arg-diff-shift_rows = 另外把 B 上移一行和下移一行再比较，报告三者中最好的（GAMES101 框架写出的图片低一行）
cmd-watch = 每次保存时，检查你在 learner/ 中写的一课的函数
arg-watch-lesson = 课的编号、序号或名字（`lesson3`、`3`、`interpolation`）
arg-watch-once = 只检查一次就退出：通过时状态为 0，否则为 1
arg-watch-max_runs = 检查 N 次后停止（含第一次），状态取最后一次的结果
flag-help = 打印帮助
flag-version = 打印版本
cmd-help = 打印本消息或给定子命令的帮助
heading-usage = 用法：
heading-commands = 命令
heading-command-value = 命令
heading-options = 选项
heading-arguments = 参数
help-default = [默认：{ $value }]
help-values = [可选值：{ $values }]

## clap 的解析错误
clap-unknown-argument = 没有参数 '{ $arg }'
clap-unknown-command = 没有子命令 '{ $name }'
clap-invalid-value = '{ $value }' 不是 '{ $arg }' 的有效值 [可选值：{ $values }]
clap-value-validation = '{ $value }' 不是 '{ $arg }' 的有效值：{ $why }
clap-missing-argument = 缺少必需的参数：{ $arg }
clap-conflict = 参数 '{ $arg }' 不能在这里使用
clap-repeated = 参数 '{ $arg }' 给了不止一次，或给的值太多
clap-more-info = 更多信息请运行 '--help'。

## tutor list
list-lesson = 课
list-name = 名字
list-title = 标题
list-yours = 你的函数（learner/）
list-footer = `tutor check lessonN --mine` 检查你的函数，并更新最后一列。
state-not-started = 尚未开始
state-failing = 未通过
state-failing-count = 未通过 { $passed }/{ $total }
state-passing = 全部通过
state-not-compiling = 无法编译

unknown-lesson =
    没有名为 '{ $key }' 的课；课程有：
    { $lessons }
    用编号、序号或名字指定一课，例如 `tutor run lesson3`、`tutor run 3` 或 `tutor run interpolation`

## tutor run、check、render、raster
run-contents = 课程目录，链接到每一课：{ $page }
run-done = { $lesson } 完成，用时 { $seconds } 秒；请打开 { $page }
check-pass = 通过
check-fail = 失败
check-input = 输入：
check-expected = 期望：
check-actual = 实际：
check-hint = 提示：
check-total = { $passed } 项通过，{ $failed } 项失败
check-picture-stuck = 图片：没有画，因为你的代码没有返回
check-picture = 图片：{ $path }（你的 | 参考 | 差异）
check-picture-not-written = 图片：没有写出（{ $why }）
render-wrote = 已写出        { $path }
raster-wrote = 已写出 { $path }
