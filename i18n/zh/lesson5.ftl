lesson5-title = 纹理映射
lesson5-formula-5_1-meaning = 存放 (u, v) 的纹素（第 i 列，从顶部数第 j 行）：u·W 是从左边缘数起的纹素数。钳制使下标留在图像内，所以 [0, 1] 之外的 uv 读到边缘纹素，而不是下标 −1 或 W。
lesson5-formula-5_2-meaning = v 沿纹理向上（OBJ 和 GAMES101 的约定），而图像的行向下，所以行号从顶部数 (1 − v)·H。不翻转的话纹理就上下颠倒。
lesson5-formula-5_3-meaning = 双线性插值：纹素中心位于 +0.5，所以减去 0.5 就是从中心量到中心；点周围的四个纹素按权重 (1−s)(1−t)、s(1−t)、(1−s)t、st 混合，权重之和为 1。越过边缘的下标被钳制（clamp to edge）。
lesson5-formula-5_4-meaning = 纹理颜色成为 Blinn-Phong 的漫反射系数（第 4 课）：光源仍决定一个点有多亮，纹理决定它反射什么颜色；ka 和 ks 保持不变，所以高光保持光源的颜色。
lesson5-formula-5_5-meaning = Mipmap：第 0 级是纹理本身，之后每一级宽高各减半，每个纹素是下一级 2×2 个纹素的平均值，直到只剩一个纹素（1024² 的纹理有 11 级）。
lesson5-formula-5_6-meaning = 一个像素跨越多少个第 0 级纹素：到相邻像素的 uv 步长，以纹素计，取两个方向中较长的。课程讲义把它画成像素在纹理中的足迹（footprint）。
lesson5-formula-5_7-meaning = 纹素与像素一样大的那一级：足迹为 4 个纹素时读第 2 级，它的每个纹素是第 0 级 4×4 个纹素的平均。
lesson5-formula-5_8-meaning = 三线性插值：在 D 两侧的两级上各做双线性插值 (5.3)，按 D 的小数部分混合，这样级别在像素之间平滑变化，而不是出现可见的条带。
lesson5-summary = 纹理给表面上每个点自己的颜色。每个顶点带有纹理坐标 (u, v)，u 在图像上从左到右、v 从下到上；光栅化把它们透视校正插值（第 3 课）到每个像素，查找再把像素的 (u, v) 变成一个纹素：第 ⌊u·W⌋ 列、第 ⌊(1 − v)·H⌋ 行 (5.1)，v 要翻转，因为图像的行是自上而下的 (5.2)。[0, 1] 之外的 uv 被钳制到边缘纹素，绝不会是下标 −1 或 W。最近邻过滤返回那一个纹素；双线性插值混合点周围的四个纹素中心 (5.3)，在一个纹素覆盖许多像素时很重要。找到的颜色成为 Blinn-Phong 中的 kd (5.4)。课程框架（`Texture::getColor`）不做钳制：刚好在 [0, 1] 之外的 uv 会读到图像的下一行或图像之外的内存，所以查找前要先钳制。反过来，当一个像素覆盖许多纹素时（缩小：伸向地平线的平面），一个或四个纹素代表不了全部，纹理就会走样；Mipmap 把纹理保存为逐级减半的尺寸 (5.5)，每个像素读取纹素大小与其足迹相当的那一级 (5.6)、(5.7)，并混合两级 (5.8)。
lesson5-step-1 = 加载一个顶点带 uv（OBJ 的 `vt` 行）的模型和一张 W×H 的纹理。
lesson5-step-2 = 顶点阶段把每个顶点的 uv 与其位置和法线一起传下去。
lesson5-step-3 = 光栅化；在每个被覆盖的像素上对 uv 做透视校正插值（第 3 课，(3.2)）。
lesson5-step-4 = 把 u 和 v 钳制到 [0, 1]；纹素是第 ⌊u·W⌋ 列、第 ⌊(1 − v)·H⌋ 行，再钳制到 W − 1 和 H − 1 (5.1)、(5.2)。
lesson5-step-5 = 最近邻：取那个纹素。双线性插值：平移 −0.5 到纹素中心，取点周围的 2×2 个纹素，用权重 s、t 混合 (5.3)。
lesson5-step-6 = 把颜色作为 Blinn-Phong 中的 kd，光源、ka 和 ks 与第 4 课相同 (5.4)。
lesson5-step-7 = 为了缩小，先构建一次 Mipmap：每一级是下一级的 2×2 平均，直到 1×1 (5.5)。
lesson5-step-8 = 绘制之后，求每个像素到其右邻和上邻的 uv 步长（以纹素计）；L 取较长者 (5.6)，D = log2 L (5.7)。
lesson5-step-9 = 在第 ⌊D⌋ 级和第 ⌊D⌋ + 1 级上做双线性插值，再按 D − ⌊D⌋ 混合 (5.8)。
lesson5-look-1 = 图 1：纹理决定颜色，光源决定亮度；高光保持白色。
lesson5-look-2 = 图 2：一个三角形在两个空间中。它的三个 uv 张成纹理上的一块；标记像素插值得到的 uv 落在高亮的纹素里，像素显示的就是该纹素的颜色。
lesson5-look-3 = 图 3：纹素比像素大时，最近邻给出平坦的 7×7 方块，双线性插值给出平滑的渐变；两者之差在纹素中心（圆环）为 0，在纹素边界最大。
lesson5-look-4 = 图 4：在标出的 [0, 1]² 之外，边缘纹素被重复成条纹，每个角上的纹素填满整个角；作为对比的 "repeat" 则会平铺纹理；课程未钳制的 getColor 在正方形左右读到相邻的行，在上下读到洋红色（图像之外）。
lesson5-look-5 = 图 5：只有翻转之后，棋盘格的蓝色方块 uv (0, 0) 才落在左下角。
lesson5-look-6 = 图 6：远处最近邻和双线性插值把棋盘格变成摩尔纹；三线性插值把它变成灰色，即其平均值。级别图朝地平线增大；在相机附近为 0（放大）。

# mod.rs
lesson5-run-run-1 = 第 5 课（纹理映射）
lesson5-run-run-2 = { $v1 }（{ $v2 } 个顶点，{ $v3 } 个三角形）
lesson5-run-run-3 = { $width } × { $height } 纹素
lesson5-run-run-4 = [0, 1] 之外的 uv
lesson5-run-run-5 = { $v2 } 个中的 { $outside } 个（{ $v3 }%）
lesson5-run-run-6 = uv 范围
lesson5-run-run-7 = 选中的三角形
lesson5-run-run-8 = 无：模型没有可见的三角形
# figures.rs
lesson5-figures-textured-model-1 = Blinn-Phong，kd = 灰色（第 4 课）
lesson5-figures-textured-model-2 = 仅纹理 texture(u, v)，无光照
lesson5-figures-textured-model-3 = Blinn-Phong，kd = 纹理 texture(u, v) (5.4)
lesson5-figures-textured-model-4 = 贴上纹理的模型
lesson5-figures-textured-model-5 = 左：与第 4 课一样，用一个灰色 kd 的 Blinn-Phong。中：在每个像素透视校正插值的 (u, v) 处纹理查找返回的颜色，双线性插值，无光照。右：把该颜色用作 kd (5.4)：着色来自左图，颜色来自中图。高光保持白色，因为 ks 没有贴纹理。模型绕 y 轴旋转 { $v1 }°，相机距离 { $v2 } 个单位、仰角 { $v3 }°，{ $v4 }×{ $v5 } 像素。
lesson5-figures-textured-model-6 = 被覆盖的像素
lesson5-figures-textured-model-7 = 绘制 / 跳过的三角形
lesson5-figures-textured-model-8 = 图 1 的过滤方式
lesson5-figures-textured-model-9 = 双线性插值 (5.3)
lesson5-figures-footprint-1 = uv 空间：纹理，v 向上 (5.2)
lesson5-figures-footprint-2 = uv 空间，放大：P → 纹素 ({ $v1 }, { $v2 }) (5.1)
lesson5-figures-footprint-3 = 屏幕：模型上的三角形 { $tri }
lesson5-figures-footprint-4 = 屏幕，放大：P = 像素 ({ $px }, { $py })，y 向上
lesson5-figures-footprint-5 = 选中的三角形
lesson5-figures-footprint-6 = { $tri }（{ $visible } 个可见像素，在所有三角形中最多）
lesson5-figures-footprint-7 = v{ $k } uv → 纹素 (5.1)
lesson5-figures-footprint-8 = { $v1 } → 第 { $v2 } 列，第 { $v3 } 行
lesson5-figures-footprint-9 = P：像素（x，y 向上）
lesson5-figures-footprint-10 = ({ $px }, { $py })
lesson5-figures-footprint-11 = P：透视校正插值的 uv → 纹素
lesson5-figures-footprint-12 = { $v1 } → 第 { $v2 } 列，第 { $v3 } 行
lesson5-figures-footprint-13 = P：像素颜色 = 纹素颜色
lesson5-figures-footprint-14 = { $colour } = { $texel_colour }
lesson5-figures-footprint-15 = 一个三角形在 uv 空间和屏幕上
lesson5-figures-footprint-16 = 上：在 uv 空间中画出的纹理，u 向右、v 向上，所以 uv (0, 0) 是它的左下角 (5.2)。描边的三角形连接三角形 { $tri } 的三个顶点 uv：纹理的这一块被拉伸到模型上的该三角形（下）。放大图为每个顶点标出其 uv 和纹素 (5.1)。P 是三角形中离其重心最近的像素：它透视校正插值的 uv { $v2 } 落在纹素 ({ $v3 }, { $v4 })（粉色）中，像素显示该纹素的颜色 { $colour }。为使像素与纹素精确对应，渲染时无光照并使用最近邻过滤。
lesson5-figures-texture-panel-1 = uv (0, 0)
lesson5-figures-texture-panel-2 = uv (1, 1)
lesson5-figures-texture-panel-3 = 三角形的 uv
lesson5-figures-texture-zoom-1 = v{ $k }  uv ({ $v2 }, { $v3 })
lesson5-figures-texture-zoom-2 = 纹素 ({ $v1 }, { $v2 })
# closeups.rs
lesson5-closeups-filters-1 = 最近邻：每个 7×7 方块一个纹素
lesson5-closeups-filters-2 = 双线性插值 (5.3)：中心之间的渐变
lesson5-closeups-filters-3 = |最近邻 − 双线性插值|
lesson5-closeups-filters-4 = 差，RGB 中的最大值
lesson5-closeups-filters-5 = 最近邻对比双线性插值，纹素比像素大
lesson5-closeups-filters-6 = 一个填满 { $side }×{ $side } 图像的四边形，显示纹理的纹素 { $i0 }–{ $v4 } × { $j0 }–{ $v6 }（列 × 从顶部数的行），即对比度最高的 { $n }×{ $n } 块，所以每个纹素覆盖 7×7 像素（放大）。按 ×{ $SHOW_ZOOM } 放大显示并画出像素网格。最近邻 (5.1) 每块重复一个纹素，在纹素边界处有硬台阶。双线性插值 (5.3) 混合每个像素 uv 周围的四个纹素中心：台阶变成渐变。圆环是纹素中心，那里 s = t = 0，双线性插值返回纹素本身：差在那里为 { $v10 }，在纹素边界上最多为 { $v11 }。
lesson5-closeups-filters-7 = 特写的纹素
lesson5-closeups-filters-8 = 第 { $i0 }–{ $v2 } 列，第 { $j0 }–{ $v4 } 行
lesson5-closeups-filters-9 = 每个纹素的像素数
lesson5-closeups-filters-10 = 纹素中心处最大 |最近邻 − 双线性插值|
lesson5-closeups-filters-11 = 任意处最大 |最近邻 − 双线性插值|
lesson5-closeups-clamp-panel-1 = uv [0, 1]²
lesson5-closeups-clamp-panel-2 = 一份副本
lesson5-closeups-clamp-panel-3 = u < 0：上一行
lesson5-closeups-clamp-panel-4 = 的末尾
lesson5-closeups-clamp-panel-5 = u ≥ 1：下一行
lesson5-closeups-clamp-panel-6 = 的开头
lesson5-closeups-clamp-panel-7 = v > 1：图像
lesson5-closeups-clamp-panel-8 = 之外
lesson5-closeups-clamp-panel-9 = v < 0：图像之外
lesson5-closeups-clamp-panel-10 = 洋红色：图像之外的下标
lesson5-closeups-clamp-panel-11 = （在 C++ 中：其他内存，或崩溃）
lesson5-closeups-clamp-panel-12 = 第 0 列
lesson5-closeups-clamp-panel-13 = 第 { $lw } 列
lesson5-closeups-clamp-panel-14 = 第 0 行，即顶行
lesson5-closeups-clamp-panel-15 = 第 { $lh } 行，即底行
lesson5-closeups-clamp-panel-16 = 纹素 (0, 0)
lesson5-closeups-clamp-panel-17 = 纹素 ({ $lw }, 0)
lesson5-closeups-clamp-panel-18 = 纹素 (0, { $lh })
lesson5-closeups-clamp-panel-19 = 纹素 ({ $lw }, { $lh })
lesson5-closeups-clamp-1 = 钳制到边缘 (5.1)，tutor 的查找
lesson5-closeups-clamp-2 = repeat，仅作对比
lesson5-closeups-clamp-3 = 课程的 getColor：不钳制
lesson5-closeups-clamp-4 = [0, 1] 之外的 uv：tutor 会钳制，课程的 getColor 不会
lesson5-closeups-clamp-5 = 一个 uv 在两个方向上都从 −0.5 到 1.5 的四边形，最近邻过滤；虚线正方形是 uv [0, 1]²，即纹理本身。在它之外，(5.1) 先把 u 和 v 钳制到 [0, 1]，所以正方形左边的每个像素读第 0 列，上方的每个像素读第 0 行，依此类推：边缘纹素被向外抹成条纹，每个角显示单个纹素。不钳制的话，对 { $width } 个纹素宽的纹理，u = −0.5 会要第 { $v1 } 列，u = 1.5 会要第 { $v2 } 列：读到图像之外。纹理有 64 个各不相同的纹素且没有边框，所以每条条纹都能看出它重复的是哪个纹素。中，仅作对比："repeat"（GL_REPEAT）会让 uv 回绕，平铺纹理。右：课程框架的 Texture::getColor，它不钳制：它读 image_data.at(row, col)，col = u·W、row = (1 − v)·H 向零截断，而 OpenCV 的行在内存中首尾相接，所以越过右边缘的列读到下一行的开头，负的列读到上一行的末尾，图像之外的行读到不属于纹理的内存（这里有 { $outside } 个像素，洋红色）。学生会碰到的读取：Spot 的 uv 达到 u = −0.052，在它 1024 纹素宽的纹理上是第 { $v5 } 列，即上一行的末尾；它的 v = 1.00065 给出第 −0.67 行，向零截断把它变成第 0 行，掩盖了问题。
lesson5-closeups-clamp-6 = u = −0.5 → 列
lesson5-closeups-clamp-7 = ⌊u·W⌋ = { $v1 } → 钳制为 { $v2 }
lesson5-closeups-clamp-8 = u = 1.5 → 列
lesson5-closeups-clamp-9 = ⌊u·W⌋ = { $v1 } → 钳制为 { $v2 }
lesson5-closeups-clamp-10 = 所有像素都是有限值（不崩溃，没有垃圾值）
lesson5-closeups-clamp-11 = 课程的 getColor，读到图像之外的像素
lesson5-closeups-clamp-12 = 课程的 getColor 在 Spot 的 u = −0.052、v = 0.5 处（1024²）
lesson5-closeups-clamp-13 = 第 { $v1 } 列，第 { $v2 } 行：平坦下标 { $flat } = 纹素 { $v4 }
lesson5-closeups-checker-panel-1 = 蓝色在顶部：v 没有翻转 ✗
lesson5-closeups-checker-panel-2 = 蓝色 = uv (0, 0) 在底部 ✓
lesson5-closeups-checker-panel-3 = uv (0, 1)
lesson5-closeups-checker-panel-4 = uv (1, 1)
lesson5-closeups-checker-panel-5 = uv (1, 0)
lesson5-closeups-checker-panel-6 = uv (0, 0)
lesson5-closeups-v-flip-1 = row = ⌊(1 − v)·H⌋ (5.2) ✓
lesson5-closeups-v-flip-2 = row = ⌊v·H⌋，忘了翻转 ✗
lesson5-closeups-v-flip-3 = 模型，有翻转 ✓
lesson5-closeups-v-flip-4 = 模型，没有翻转 ✗
lesson5-closeups-v-flip-5 = 未找到
lesson5-closeups-v-flip-6 = { $side }×{ $side } 中的 ({ $x }, { $y })，y 向上
lesson5-closeups-v-flip-7 = v 的翻转：v 向上，图像的行向下
lesson5-closeups-v-flip-8 = 上：棋盘格（assets/checker.png）贴在 uv (0, 0) 位于左下角的四边形上。棋盘格的蓝色方块存放在图像的底部几行，那里 v 接近 0。按 (5.2)，row = ⌊(1 − v)·H⌋，它落在 uv (0, 0) 所在的左下角。不翻转（row = ⌊v·H⌋，本课为演示而写）时，uv (0, 0) 读到图像的顶行，蓝色方块移到左上角：纹理上下颠倒了。下：在模型上用本课的纹理做同样两种查找（最近邻，无光照）；用默认的 uv_grid.png 时，绿色 = v 应朝球的顶部变亮，不翻转时则朝底部变亮。
lesson5-closeups-v-flip-9 = 有翻转时蓝色方块的中心
lesson5-closeups-v-flip-10 = 没有翻转时蓝色方块的中心
# minify.rs
lesson5-minify-ground-1 = 地面（本课构建）
lesson5-minify-figure-1 = 蓝色虚线：中间一列中 D = { $from } 处
lesson5-minify-figure-2 = 最近邻，第 0 级 (5.1)：远处有摩尔纹
lesson5-minify-figure-3 = 双线性插值，第 0 级 (5.3)：仍有摩尔纹
lesson5-minify-figure-4 = 三线性 Mipmap (5.8)：远处变灰
lesson5-minify-figure-5 = 级别 D (5.7)
lesson5-minify-figure-6 = 每个像素读取的级别 D
lesson5-minify-figure-7 = { $name }，远处条带 ×{ $CLOSEUP_ZOOM }
lesson5-minify-figure-8 = { $v2 } 个像素上 { $v1 }
lesson5-minify-figure-9 = 缩小：最近邻、双线性插值与三线性 Mipmap
lesson5-minify-figure-10 = 一张 { $CHECKER_TEXELS }×{ $CHECKER_TEXELS }、格子为 { $CHECK_TEXELS } 个纹素的棋盘格，贴在伸向地平线的地面上，{ $v4 }×{ $v5 } 像素。在相机附近一个像素覆盖不到一个纹素；在远处覆盖几十个，而一个纹素（最近邻）或四个（双线性插值）代表所有这些：格子走样成摩尔纹。Mipmap 把纹理保存为 { $levels } 级，每个纹素是下一级 2×2 个纹素的平均 (5.5)；每个像素读第 D = log2 L 级，L 是其足迹以纹素计的较长边 (5.6)、(5.7)，由 uv 到下一个像素的变化得到，并混合 D 两侧的两级 (5.8)。虚线以上 D ≥ { $from }：一个像素跨越 { $v8 } 个纹素，即两个格子，第 { $from } 级是均匀的 0.5。那里平均 |c − 0.5| 为 { $v10 }（最近邻）、{ $v11 }（双线性插值）和 { $v12 }（三线性）。D 在底部中间为 { $v13 }，在虚线正下方为 { $v14 }。下排：第 { $x0 }–{ $v16 } 列、第 { $y0 }–{ $v18 } 行（y 向上），放大 ×{ $CLOSEUP_ZOOM }。
lesson5-minify-figure-11 = Mipmap 级数
lesson5-minify-figure-12 = 底部中间像素的级别 D
lesson5-minify-figure-13 = 像素 ({ $v1 }, { $probe_y }) 的级别 D
lesson5-minify-figure-14 = D ≥ { $from } 处的平均 |c − 0.5|，最近邻
lesson5-minify-figure-15 = D ≥ { $from } 处的平均 |c − 0.5|，双线性插值
lesson5-minify-figure-16 = D ≥ { $from } 处的平均 |c − 0.5|，三线性
# checks.rs
lesson5-checks-a_known_texel_has_its_colour-about = 4×3 纹理中纹素 (2, 1) 的中心读到该纹素，最近邻和双线性插值皆然
lesson5-checks-v_is_flipped_row_is_one_minus_v_times_h-about = (5.2) 行号是 ⌊(1 − v)·H⌋：v = 0.9 靠近顶行，v = 0.1 靠近底行
lesson5-checks-uv_is_clamped_at_the_edges-about = (5.1) u, v ∈ {"{"}−0.05, 0, 1, 1.0007{"}"} 读到边缘纹素，绝不是下标 −1 或 W
lesson5-checks-bilinear_weights_at_texel_centres_and_corners-about = (5.3) 双线性插值在纹素中心 s = t = 0（纹素本身），在纹素角上为 ½（四个的平均）
lesson5-checks-bilinear_is_the_weighted_mean_of_four_texels-about = (5.3) 双线性插值在 s = 0.25、t = 0.75 处的颜色是 (1−s)(1−t)·c00 + s(1−t)·c10 + (1−s)t·c01 + st·c11
lesson5-checks-nearest_and_bilinear_agree_at_texel_centres-about = (5.1)、(5.3) 在 5×7 纹理的全部 35 个纹素中心，最近邻和双线性插值都返回该纹素
lesson5-checks-the_blue_texel_of_uv_0_0_lands_bottom_left_in_the_image-about = (5.2) 经过整条管线：左下角的纹素出现在写出图像的左下角
lesson5-checks-the_render_reads_the_texture_at_perspective_correct_uv-about = 倾斜四边形的每个像素显示其视线与四边形交点 uv 处的纹理
lesson5-checks-kd_from_the_texture_changes_only_the_diffuse_term-about = (5.4) 改变纹素只让颜色改变 Δkd·Σ (I/r²)·max(0, n·l)，别无其他
lesson5-checks-a-known-texel-has-its-colour-1 = 4×3 纹理，除纹素（第 2 列，从顶部数第 1 行）为红色外都是灰色；uv = (0.625, 0.5)，即它的中心
lesson5-checks-a-known-texel-has-its-colour-2 = 最近邻 = 双线性插值 = (1.000, 0.000, 0.000)
lesson5-checks-a-known-texel-has-its-colour-3 = 最近邻 = { $v1 }，双线性插值 = { $v2 }
lesson5-checks-a-known-texel-has-its-colour-4 = 纹素从顶部开始逐行存放，纹素 (i, j) 的下标为 j·W + i；W 和 H 弄反、按列存放的下标或漏掉 v 的翻转都会读到别的纹素
lesson5-checks-v-is-flipped-row-is-one-minus-v-times-h-1 = 4×5 纹理（H = 5），u = 0.3，v = 0.9、0.7、0.5、0.1
lesson5-checks-v-is-flipped-row-is-one-minus-v-times-h-2 = 行 ⌊(1 − v)·5⌋ = { $expected }，纹素 (1, 行) 的颜色
lesson5-checks-v-is-flipped-row-is-one-minus-v-times-h-3 = 行 { $rows }{ $v2 }
lesson5-checks-v-is-flipped-row-is-one-minus-v-times-h-4 = v 没有翻转：row = v·H 而不是 (1 − v)·H。v 沿纹理向上，图像的行向下 (5.2)
lesson5-checks-uv-is-clamped-at-the-edges-1 = uv ({ $u }, { $v }) → { $got }，应为 { $want }
lesson5-checks-uv-is-clamped-at-the-edges-2 = 双线性插值在 uv ({ $u }, { $u }) = { $v3 }，应为角点 { $v4 }
lesson5-checks-uv-is-clamped-at-the-edges-3 = 4×3 纹理，u 和 v 各取 {"{"}−0.05, 0, 1, 1.0007{"}"}：16 次最近邻查找和 4 次双线性插值查找
lesson5-checks-uv-is-clamped-at-the-edges-4 = 第 0、0、3、3 列和第 2、2、0、0 行，以及这些纹素的颜色
lesson5-checks-uv-is-clamped-at-the-edges-5 = 20 个全部符合预期
lesson5-checks-uv-is-clamped-at-the-edges-6 = uv 没有钳制：下标为 −1 或 W。先把 u 和 v 钳制到 [0, 1]，再把下标钳制到 W − 1 和 H − 1，因为 u = 1 给出 ⌊1·W⌋ = W，超出最后一列 (5.1)
lesson5-checks-bilinear-weights-at-texel-centres-and-corners-1 = 4×4 纹理；纹素 (1, 2) 的中心 uv (0.375, 0.375)；纹素 (1..2, 1..2) 的角 uv (0.5, 0.5)
lesson5-checks-bilinear-weights-at-texel-centres-and-corners-2 = 中心：s = t = 0，颜色 { $v1 }；角：块 (1, 1)，s = t = 0.5，颜色 { $v2 }（平均）
lesson5-checks-bilinear-weights-at-texel-centres-and-corners-3 = 中心：块 ({ $i }, { $j })，s = { $s }，t = { $t }，颜色 { $v5 }；角：块 ({ $ci }, { $cj })，s = { $cs }，t = { $ct }，颜色 { $v10 }
lesson5-checks-bilinear-weights-at-texel-centres-and-corners-4 = 双线性插值漏了 −0.5：纹素中心在 +0.5，所以先取 x = u·W − 0.5、y = (1 − v)·H − 0.5，再求 ⌊x⌋、⌊y⌋ 和权重 (5.3)
lesson5-checks-bilinear-is-the-weighted-mean-of-four-texels-1 = 4×4 纹理，uv (0.4375, 0.4375)：x = 1.25，y = 1.75
lesson5-checks-bilinear-is-the-weighted-mean-of-four-texels-2 = 权重弄反了，或者 t 是向上量的：s 朝第 i + 1 列（右）增大，t 朝第 j + 1 行（图像向下）增大，c = (1−s)(1−t)·c(i,j) + s(1−t)·c(i+1,j) + (1−s)t·c(i,j+1) + st·c(i+1,j+1) (5.3)
lesson5-checks-nearest-and-bilinear-agree-at-texel-centres-1 = 5×7 纹理，uv 取 35 个纹素中心 ((i + 0.5)/W, 1 − (j + 0.5)/H)
lesson5-checks-nearest-and-bilinear-agree-at-texel-centres-2 = 双线性插值漏了 −0.5（纹素中心在 +0.5），或者最近邻用了四舍五入而不是向下取整：两种过滤在纹素中心都必须返回该纹素本身
lesson5-checks-nearest-and-bilinear-agree-at-texel-centres-3 = 最大差 { $v1 }，在纹素 { $v2 }
lesson5-checks-the-blue-texel-of-uv-0-0-lands-bottom-left-in-the-image-1 = 8×8 纹理，只有纹素 (0, 7)（图像的左下角）是蓝色；uv (0, 0) 在左下角的四边形，64×64 像素
lesson5-checks-the-blue-texel-of-uv-0-0-lands-bottom-left-in-the-image-2 = 写出的图像在第 3 列、第 60 行（左下）为蓝色，第 3 行（左上）为灰色
lesson5-checks-the-blue-texel-of-uv-0-0-lands-bottom-left-in-the-image-3 = 左下 { $v1 }，左上 { $v2 }
lesson5-checks-the-blue-texel-of-uv-0-0-lands-bottom-left-in-the-image-4 = v 没有翻转（row = v·H 而不是 (1 − v)·H），或者帧缓冲（y 向上）写入图像时没有翻转行：uv (0, 0) 的纹素存放在图像的底行 (5.2)
lesson5-checks-the-render-reads-the-texture-at-perspective-correct-uv-1 = 倾斜 62° 的四边形，64×64 像素，16×16 纹理，红 = u、绿 = v；每个被覆盖像素与其视线和四边形交点 uv 处的纹理对比
lesson5-checks-the-render-reads-the-texture-at-perspective-correct-uv-2 = 超过 600 个被覆盖像素，每个颜色误差在 0.002 以内
lesson5-checks-the-render-reads-the-texture-at-perspective-correct-uv-3 = { $pixels } 个像素，最大差 { $worst }，在像素 { $at }
lesson5-checks-the-render-reads-the-texture-at-perspective-correct-uv-4 = uv 用屏幕空间权重插值（朴素插值）：透视下要先除以 w（如同透视除法），即使用第 3 课的透视校正插值权重 (3.2)；或者查找时翻转了 v，或纹素偏移错了
lesson5-checks-kd-from-the-texture-changes-only-the-diffuse-term-1 = 本课在一个点上的着色，kd = 纹素红色 (1, 0, 0) 对比 kd = 纹素黑色 (0, 0, 0)
lesson5-checks-kd-from-the-texture-changes-only-the-diffuse-term-2 = 差为 ({ $irradiance }, 0, 0)，黑色纹素仍被环境光和高光照亮
lesson5-checks-kd-from-the-texture-changes-only-the-diffuse-term-3 = 差为 ({ $x }, { $y }, { $z })，黑色纹素给出 ({ $x2 }, { $y2 }, { $z2 })
lesson5-checks-kd-from-the-texture-changes-only-the-diffuse-term-4 = 纹理只能替换 kd (5.4)：把整个 Blinn-Phong 之和乘以纹素，或把它用作 ka 或 ks，会让高光和环境光项也变暗
# checks_mipmap.rs
lesson5-checks-mipmap-the_course_get_color_reads_the_next_row_or_outside_the_image-about = GAMES101 的 getColor 不钳制：在 4×3 纹理上 u = 1 读到下一行，v < 0 越过缓冲区
lesson5-checks-mipmap-each_mip_level_is_the_mean_of_two_by_two_texels-about = (5.5) 4×4 纹理的第 1 级平均 2×2 个纹素，第 2 级平均全部 16 个；1024² 有 11 级，5×3 有 3 级
lesson5-checks-mipmap-a_quad_shrunk_four_times_reads_level_two-about = (5.6)、(5.7) 256² 纹理贴在填满 64×64 像素的四边形上：每像素 4 个纹素，处处 D = 2
lesson5-checks-mipmap-trilinear_blends_the_two_levels_around_d-about = (5.8) 在 D = 1.25 处颜色为 0.75·第 1 级 + 0.25·第 2 级：0.75·0.1 + 0.25·0.5 = 0.2
lesson5-checks-mipmap-the_level_on_the_ground_plane_matches_the_ray_cast_footprint-about = (5.6)、(5.7) 渲染出的地面的 D 等于由光线投射求出的足迹的 log2
lesson5-checks-mipmap-trilinear_turns_the_far_checker_grey-about = (5.8) 在一个像素跨越两个格子处（D ≥ 3），三线性读到 0.5；最近邻仍读到 0.15 或 0.85
lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-1 = uv ({ $x }, { $y })：课程 { $lands_on }，钳制后 { $ours }
lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-2 = 越过缓冲区处图中显示 { $past }，而不是洋红色
lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-3 = 4×3 纹理；uv (1, 0.5)、(−0.3, 0.5)、(−0.05, 0.5)、(0.5, −0.2) 按课程 getColor 的方式读取
lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-4 = 课程：纹素 (0, 2)、(3, 0)、(0, 1)、图像之外；钳制后 (5.1)：(3, 1)、(0, 1)、(0, 1)、(2, 2)
lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-5 = 四个全部符合预期
lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-6 = 课程的读取是 at<>(row, col)，col = u·W、row = (1 − v)·H 向 0 截断，平坦下标为 row·W + col；tutor 先钳制 uv (5.1)
lesson5-checks-mipmap-each-mip-level-is-the-mean-of-two-by-two-texels-1 = 4×4 纹理，纹素 (i, j) = (0.25·i, 0.125·j, 0.5)；以及 1024×1024 和 5×3 的级数
lesson5-checks-mipmap-each-mip-level-is-the-mean-of-two-by-two-texels-2 = 第 1 级纹素 (1, 0) = (0.625, 0.0625)，第 2 级 = (0.375, 0.1875)；3、11 和 3 级
lesson5-checks-mipmap-each-mip-level-is-the-mean-of-two-by-two-texels-3 = 第 1 级纹素 (1, 0) = ({ $x }, { $y })，第 2 级 = ({ $x2 }, { $y2 })；{ $v5 }、{ $v6 } 和 { $v7 } 级
lesson5-checks-mipmap-each-mip-level-is-the-mean-of-two-by-two-texels-4 = (5.5) 第 k + 1 级的纹素是第 k 级纹素 (2i, 2j)、(2i + 1, 2j)、(2i, 2j + 1)、(2i + 1, 2j + 1) 的平均；每一级边长减半（向下取整），直到 1×1
lesson5-checks-mipmap-a-quad-shrunk-four-times-reads-level-two-1 = 256×256、格子为一个纹素的棋盘格，贴在面向相机、填满 64×64 图像的四边形上
lesson5-checks-mipmap-a-quad-shrunk-four-times-reads-level-two-2 = 全部 4096 个像素上 D = log2(256/64) = 2 ± 0.01；颜色 0.5 ± 0.001
lesson5-checks-mipmap-a-quad-shrunk-four-times-reads-level-two-3 = { $v1 } 个像素，D 从 { $lo } 到 { $hi }，最大 |c − 0.5| = { $grey }
lesson5-checks-mipmap-a-quad-shrunk-four-times-reads-level-two-4 = (5.6) L 是以第 0 级纹素计的足迹：每像素的 uv 乘以 (W, H)；(5.7) D = log2 L
lesson5-checks-mipmap-trilinear-blends-the-two-levels-around-d-1 = 4×4 纹理，第 0–1 列黑、第 2–3 列白；uv (0.3, 0.5)，D = 1、1.25、2
lesson5-checks-mipmap-trilinear-blends-the-two-levels-around-d-2 = (5.8) 把第 ⌊D⌋ 级和第 ⌊D⌋ + 1 级上的双线性插值按 t = D − ⌊D⌋ 混合：(1 − t)·低级 + t·高级
lesson5-checks-mipmap-the-level-on-the-ground-plane-matches-the-ray-cast-footprint-1 = 图 6 的地面，{ $v1 }×{ $v2 }，第 13、200、371 列，每隔 7 行（{ $compared } 个像素）
lesson5-checks-mipmap-the-level-on-the-ground-plane-matches-the-ray-cast-footprint-2 = |D − log2 L_exact| ≤ 0.02，L_exact 由穿过像素中心及其右邻、上邻的光线与平面交点的 uv 得到
lesson5-checks-mipmap-the-level-on-the-ground-plane-matches-the-ray-cast-footprint-3 = 最大 { $worst }，在像素 { $worst_at }
lesson5-checks-mipmap-the-level-on-the-ground-plane-matches-the-ray-cast-footprint-4 = D 来自到右边和上边下一个像素的 uv 差 (5.6)；uv 必须是透视校正插值的（第 3 课）
lesson5-checks-mipmap-trilinear-turns-the-far-checker-grey-1 = 图 6 的平面，D ≥ { $from } 的 { $n } 个像素（一个像素跨越 { $v3 } 个纹素，即两个格子）
lesson5-checks-mipmap-trilinear-turns-the-far-checker-grey-2 = 平均 |c − 0.5|：最近邻 { $half }（每个纹素都是 { $v2 } 或 { $v3 }），三线性 ≤ 0.001
lesson5-checks-mipmap-trilinear-turns-the-far-checker-grey-3 = 最近邻 { $nearest }，三线性 { $trilinear }
lesson5-checks-mipmap-trilinear-turns-the-far-checker-grey-4 = (5.5) 4 纹素棋盘格的第 3 级是均匀的 0.5；在 D ≥ 3 处三线性只能读第 3 级及以上 (5.8)
# practice.rs
lesson5-practice-task-texel_index = (5.1)、(5.2) W×H 纹理上存放 (u, v) 的纹素（列，行），第 0 行在顶部：u 和 v 钳制到 [0, 1]，列为 floor(u·W)，行为 floor((1 − v)·H)，分别不超过 W − 1、H − 1
lesson5-practice-start = 先钳制：let u = uv.x.clamp(0.0, 1.0)，v 同理。然后 column = floor(u·W)，row = floor((1 − v)·H)——v 向上增大，图像的行向下增大 (5.2)。u = 1 给出第 W 列，超出最后一列，所以要与 W − 1 取 min（行则与 H − 1 取 min）。
lesson5-practice-picture-caption = 本课的模型和纹理，放在课程的场景中，kd 取自你的 texel_index 选出的纹素。
lesson5-practice-v_is_flipped-about = (5.2) 在 8×4 纹理上，(0.3, 0.8) 是纹素 (2, 0)，(0.3, 0.1) 是 (2, 3)，位于纹素边界上的 (0.3, 0.5) 是 (2, 2)：row = floor((1 − v)·H)
lesson5-practice-texel_centres_give_their_own_texel-about = (5.1) 8×4 和 3×5 纹理的每个纹素的中心 ((i + ½)/W, 1 − (j + ½)/H) 给出 (i, j)
lesson5-practice-uv_is_clamped_to_the_texture-about = (5.1) u, v ∈ {"{"}−0.05, 0, 1, 1.0007{"}"} 给出 8×4 纹理内部的纹素，即钳制后 uv 的纹素
lesson5-practice-known_texels_of_the_uv_grid_have_their_colours-about = (5.1) assets/uv_grid.png 上的 uv (0.05, 0.05)、(0.5, 0.5)、(0.95, 0.95) 给出参考实现的纹素颜色
lesson5-practice-suspects-1 = v 没有翻转：v 从下到上，图像的行从上到下，所以 row = floor((1 − v)·H) (5.2)；用 row = floor(v·H) 纹理会上下颠倒
lesson5-practice-suspects-2 = 行号是 H − 1 − floor(v·H)：在 v·H 为整数处（纹素边界），这是存放 v 的纹素上面那个；row = floor((1 − v)·H) (5.2)
lesson5-practice-suspects-3 = uv 没有钳制：u = 1（或 v = 0）给出第 W 列（第 H 行），超出最后一个纹素，而 [0, 1] 之外的 uv——插值在轮廓处会产生——走得更远；把 u 和 v 钳制到 [0, 1]，下标钳制到 W − 1、H − 1 (5.1)
lesson5-practice-suspects-4 = 下标没有封顶：u 和 v 钳制了，但 u = 1 给出第 W 列、v = 0 给出第 H 行，超出最后一个纹素——与 W − 1 和 H − 1 取 min (5.1)
lesson5-practice-suspects-5 = 用了四舍五入而不是向下取整：纹素 i 覆盖 u·W ∈ [i, i + 1)，所以它的下标是 floor(u·W)，不是 round(u·W)
lesson5-practice-suspects-6 = 乘了 W − 1：纹素 i 覆盖 u·W ∈ [i, i + 1)，所以要乘以 W（和 H），再把下标钳制到 W − 1
lesson5-practice-suspects-7 = 偏移了半个纹素：−½ 属于双线性插值查找（纹素中心在 i + ½）；最近邻是 floor(u·W)
lesson5-practice-suspects-8 = 列和行弄反了：返回 (column, row)——u 选列，v 选行
lesson5-practice-suspects-9 = W 和 H 弄反了：u 跨越宽度 W（列），v 跨越高度 H（行）
lesson5-practice-hint-1 = { $actual } 在 { $w }×{ $h } 纹理之外：列为 0 … { $v4 }，行为 0 … { $v5 }；把 u 和 v 钳制到 [0, 1]，下标钳制到 W − 1、H − 1 (5.1)
lesson5-practice-hint-2 = 把 u、v 钳制到 [0, 1] 之后，column = floor(u·W)，row = floor((1 − v)·H) (5.1)、(5.2)：这里 u·W = { $v1 }，(1 − v)·H = { $v2 }，所以是 { $expected }
lesson5-practice-compare-1 = texel_index(uv = { $v1 }, { $w }, { $h })
lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-1 = tutor 的资源文件
lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-2 = 重新安装 assets 文件夹
lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-3 = { $DEFAULT_TEXTURE }（{ $w }×{ $h }），uv { $v4 }
lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-4 = 纹素 { $expected }，RGB ({ $x }, { $y }, { $z })
lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-5 = 纹素 { $actual }，RGB ({ $x }, { $y }, { $z })
lesson5-practice-picture-1 = 第 5 课的纹理查找
# single words drawn in the images
lesson5-label-corner = 角：
lesson5-label-zoomed = 放大
lesson5-label-nearest = 最近邻
lesson5-label-bilinear = 双线性插值
lesson5-label-trilinear = 三线性
