# HTML 页面的框架（src/report/page.rs、src/report/contents.rs）。各课自己的文字以后再译（见 i18n/README.md）。
page-lesson-title = 第 { $number } 课：{ $title }
page-all-lessons = ← 全部课程
page-look = 要看什么
page-overview = 图解本阶段
page-steps = 本阶段的步骤
page-formulas = 公式与图
page-yourself = 自己动手写
page-yourself-where = 在 <code>{ $file }</code> 中；<code>tutor check { $id } --mine</code> 检查它，<code>tutor run { $id } --mine</code> 画出它。
page-numbers = 关键数值
page-blocks = 矩阵与表格
page-more = 更多图片
page-toc = 本页内容
page-toc-figures = 各图及其位置
page-toc-after = 在 ({ $tag }) 之后
page-toc-top = 在顶部
page-toc-more = 在“更多图片”中
page-figure = 图 { $number }
page-shows = 展示
page-look-figure = 图 { $number }：
page-look-label = 看：
page-as-text = 纯文本
page-pixels = { $width } × { $height } 像素
contents-title = tutor：光栅化管线，一课一个阶段
contents-heading = 光栅化管线，一课一个阶段
contents-summary = 本课程共 { $count } 课，每课讲软件光栅化器的一个阶段（GAMES101 作业 3，tinyrenderer），全都运行在同一个共享的光栅化器上。每页把本阶段的公式放在展示它们的图旁边，并给出这次运行的数值。<code>tutor run all --out DIR</code> 写出这些页面；<code>tutor run all --mine</code> 在参考实现旁边加上你自己写的每一课。
contents-lesson = 第 { $number } 课　{ $title }
contents-your-version = （你的版本）
contents-mine = 你的版本，用你在 <code>learner/</code> 中写的函数画出：<a href="{ $page }">{ $page }</a>
contents-not-written = 这里还没有写出：<code>tutor run { $id } --out { $dir }</code>
# `tutor explain` 和 `tutor run` 在终端里的框架（src/report/mod.rs）。
explain-formulas = 公式
explain-steps = 步骤
explain-yourself = 自己写：{ $file }（`tutor check { $id } --mine` 检查它）
run-key-numbers = 关键数值
run-pictures = 图
run-wrote = 已写入
