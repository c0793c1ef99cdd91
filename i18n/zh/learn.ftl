# `tutor check --mine` 和 `tutor hint` 对学习者的函数说的话（src/learn_cmd.rs）。
learn-progress-not-recorded = 注意：无法把进度记录到 { $path }（{ $why }）
learn-progress-not-recorded-advice = 注意：无法把进度记录到 { $path }（{ $why }）；请把 TUTOR_STATE 设为一个可写的文件，否则 `tutor list` 不会显示这次检查
learn-your-functions = 你在 { $file } 中的函数
learn-not-compiling = 无法编译
learn-not-compiling-total = 0/{ $total } 项已检查 —— 请先修好 { $file }（编译器的消息在上面）；其他课不受影响
learn-passed = { $passed }/{ $total } 项通过
learn-all-pass = —— 每项检查都通过了。干得好。
learn-not-written = —— 还没有写：打开 { $file }（`tutor hint { $id }` 告诉你如何开始）
learn-first-failure = —— `tutor hint { $id }` 解释第一个失败
hint-tasks = 要写的函数：
hint-all-pass = 用你的函数，全部 { $total } 项检查都通过了。`tutor run { $id } --mine` 用它们画出本课的图，放在参考实现的旁边。
hint-start = 如何开始：{ $text }
hint-stopped = { $check } 被停止：{ $why }
hint-stuck = 不返回的函数卡在了循环里：条件永远不变的 `while`、没有 `break` 的 `loop`、朝错误方向走的计数器。这项检查做的是：{ $about }
hint-panic = panic 是你函数里的 bug：索引越界、对 None 调用 unwrap、整数除以零。上面一行说明了位置。这项检查做的是：{ $about }
hint-fails = { $check } 未通过：{ $about }
hint-hint = 提示：{ $text }
hint-total = { $passed }/{ $total } 项检查通过。
# What stopped the learner's code (src/practice.rs) and what is being built (src/delegate.rs).
caught-function-line = { $function }，第 { $line } 行
caught-line = 第 { $line } 行
caught-not-written = 还没有写：打开 { $file }（{ $function }）
caught-panicked = 你的代码在 { $location } 处 panic：{ $message }
caught-not-run = 没有运行：{ $because }
caught-timed-out = 你的 `{ $function }` 在 { $seconds } 内没有返回（死循环？）；用 --time-limit SECS 改变时限
caught-check-timed-out = 用你的代码做的检查在 { $seconds } 内没有结束；用 --time-limit SECS 改变时限
building-your-code = 正在编译你的代码（{ $what }）…
building-every-lesson = { $folder } 中的每一课
# What to look at in `tutor run LESSON --mine` (src/learn_cmd.rs).
mine-look-1 = 图片：左边是你的，中间是参考实现的，右边是两者之差——逐位相同处为黑色，某个通道相差 32/255 或更多处为淡黄色。
mine-look-2 = 差异亮起的位置说明你的函数在哪些输入上出错：处处都亮（公式错了），在边缘（平局或截断的规则），在一半区域（符号或翻转）。
mine-look-3 = 下面的检查对每个失败给出输入、期望值和你的值，并给出一条指出可能错误的提示；`tutor hint` 会重复第一条。
# The report of the learner's checks and the picture of their functions (src/practice.rs,
# src/learn_cmd.rs).
practice-hint-endless = 通常的原因是循环条件永远不变，或者循环计数的方向反了
practice-hint-panic = panic 说明你的函数有 bug；上面一行指出了位置
practice-did-not-return = 你的代码在 { $check } 中没有返回
practice-figure-title = 你的函数与参考实现的对比
practice-figure-caption = { $what } 左：用你在 { $file } 中的函数画出；中：同样的画面用参考实现的函数画出；右：每个像素最大的通道差（黑 = 相同，淡黄 = 32/255 或更多）。
practice-panel-yours = 你的（{ $file }）
practice-panel-reference = 参考实现
practice-panel-difference = 差异
practice-bar = |Δ| /255
practice-number-psnr = PSNR：你的对比参考实现
practice-number-within = 在 8/255 内的像素
practice-number-differ = 有任何差异的像素
practice-number-file = 你的文件
practice-number-passed = 通过的检查
practice-number-state = 状态
practice-number-picture = 图片
practice-block-checks = 你的函数的检查
# Building and running the learner's programs (src/runner.rs).
runner-no-tutor-folder = 你的代码要在 tutor 的文件夹中编译，而 { $folder } 已经不在了；请在 tutor 的克隆中运行 `cargo run -- ...`
runner-cargo-unfinished = cargo 没有结束
runner-build-failed = cargo build 失败
runner-not-built = 包含你各课代码的程序（{ $lessons }）没有编译出来：{ $why }
runner-signal-6 = 它中止了（信号 6）：最常见的是栈溢出——一个无休止地调用自己的函数
runner-signal-11 = 它崩溃了（信号 11，段错误）
runner-signal-9 = 它被杀掉了（信号 9）：内存不够？
runner-signal = 它被信号 { $signal } 停止了
runner-no-status = 它停止了，没有退出状态
# tutor watch (src/watch.rs) and the learner's programs ending badly (src/delegate.rs).
watch-command-empty = { $var } 已设置但为空；取消它，或给出一条命令，例如 `cargo test`
watch-no-exe = 找不到 tutor 自己的程序：{ $cause }
watch-fix-var = 检查 { $var }
watch-fix-path = 检查 cargo 是否在你的 PATH 中
watch-cannot-start = 无法启动 `{ $command }`：{ $cause }；{ $fix }
watch-passed = ── { $lesson }：检查通过 ──
watch-exit-status = 退出状态 { $code }
watch-by-signal = 被信号停止
watch-failed = ── { $lesson }：检查没有通过（{ $how }）；修改你的代码后再保存 ──
watch-not-a-folder = 无法监视 { $dir }：它不是文件夹；把你写的本课函数放进那个文件夹，或让 { $var } 指向你的文件夹
watch-no-folder = 无法监视 { $dir }：它不存在；把你写的本课函数放进那个文件夹，或让 { $var } 指向你的文件夹
watch-cannot-watch = 无法开始监视 { $dir }：{ $cause }
watch-stopped = 对 { $dir } 的监视停止了
watch-error = ── 监视报告了一个错误：{ $cause }；仍在监视 ──
watch-start = ── { $lesson }（{ $title }）：{ $command } ──
watch-watching = ── 正在监视 { $dir } 的变化（按 Ctrl-C 停止）──
watch-changed = ── { $changed } 有改动：正在检查 { $lesson } ──
delegate-lesson-check = { $lesson } 的检查
delegate-render = 用你的代码进行的渲染
delegate-crashed = { $what } 没有完成：{ $why }——很可能是你的代码造成的；tutor 继续运行
delegate-stopped = { $what } 被停止了：它运行得远远超过了时限 { $limit }
watch-cannot-watch-dir = 无法监视 { $dir }：{ $cause }
