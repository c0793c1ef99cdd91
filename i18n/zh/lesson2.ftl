lesson2-title = 内部测试与重心坐标
lesson2-formula-2_1-meaning = 边函数：p 在边 a → b 左侧（屏幕 y 向上）时为正，在边所在直线上为零，在右侧为负；其大小是三角形 (a, b, p) 面积的两倍。
lesson2-formula-2_2-meaning = 重心坐标：每个边函数除以它在对面顶点处的值，这个值对三个边函数都相同，即两倍的有向面积；当且仅当 p 在三角形内部时三者都 ≥ 0。
lesson2-formula-2_3-meaning = 左上规则：上边是水平的、三角形在它下方；左边是三角形位于其右侧的边。两个三角形共享的边，恰好只对其中一个是上边或左边。
lesson2-formula-2_4-meaning = 重心坐标是权重：用它们混合顶点就重建出该点，用它们混合深度或颜色就是对这些量做插值（第 3 课）。
lesson2-formula-2_5-meaning = 包围盒：只测试中心 x + ½ 可能落在三角形内的像素，且绝不测试 W×H 图像之外的像素。
lesson2-formula-2_6-meaning = 深度缓冲为每个像素保存迄今最近片元的 NDC z；清为 +∞，所以像素上的第一个片元总能通过。
lesson2-formula-2_7-meaning = 深度测试，即阶段 depth_test：把片元的 z 与存储的 z 比较，仅当更近（更小）时才替换；相等时保留先到的片元。三角形的顺序从此不再重要。
lesson2-formula-2_8-meaning = 缓冲里存的是什么：投影变换 (1.5) 的第三行除以 w。它是观察深度 d 的双曲线——近平面处为 −1，远平面处为 +1，大部分取值范围都用在近平面之后不远处——而在屏幕上是仿射的，这就是 (3.4) 用屏幕权重对它插值的原因。
lesson2-formula-2_9-meaning = 存储的 z 的一个步长 Δz 在深度 d 处对应的深度差，由 (2.8) 的斜率得出：它按 d² 和 1/n 增长。比这更靠近的两个表面会得到相同的 z，测试在它们之间随机选择：这就是 z-fighting（深度冲突）。
lesson2-formula-2_10-meaning = 屏幕上的绕序就是两倍面积的符号，即 (2.2) 的分母。从外面看按逆时针列出的封闭网格，其背面在屏幕上是顺时针的；剔除它们在扫描前省下一半工作，但不能代替深度测试。
lesson2-formula-2_11-meaning = 在除法之前，裁剪器在每个三角形穿过近平面 z = −w 处把它切开；属性在同一个 t 处切开。先做除法是错的：位于眼睛后方的角 w < 0，x/w、y/w 会把它翻到图像的另一侧。
lesson2-summary = 当像素中心 (i + ½, j + ½) 位于三角形内部时，该像素被覆盖。三个边函数 (2.1) 说明中心位于每条边的哪一侧；除以两倍面积后它们就是重心坐标 (α, β, γ) (2.2)，即由顶点重建该点的权重 (2.4)，之后也用来对深度和属性插值。恰好落在边上的中心按左上规则 (2.3) 只归一个三角形，所以网格既没有缝隙也没有重复覆盖。只测试三角形包围盒（裁到图像范围内）中的像素 (2.5)。三角形重叠的地方由深度缓冲决定：它先清为 +∞ (2.6)，为每个像素保存迄今最近片元的 NDC z，新片元仅在更近时才替换它 (2.7)——即 depth_test 阶段——因此三角形的顺序无关紧要，而对于循环重叠的三角形，任何排序都做不到这一点（画家算法）。它存的 NDC z 是观察深度的双曲线 (2.8)：离相机近处精确，远处粗糙 (2.9)，相距极近的表面在那里互相争夺。背向的三角形可以先按屏幕上的绕序丢弃 (2.10)。在除以 w 之前，三角形在穿过近平面的地方于裁剪空间中被裁剪 (2.11)，所以眼睛后方的角永远不会翻到另一侧。
lesson2-step-1 = 从 `prepare` 取得三角形的屏幕顶点 a, b, c（像素，y 向上）：近平面裁剪、除以 w、视口变换（第 1 课）。
lesson2-step-2 = 计算 a, b, c 的包围盒，收缩到其中的像素中心，并裁到图像范围内 (2.5)。
lesson2-step-3 = 对包围盒中的每个像素（从最下面一行开始），在其中心计算三个边函数 (2.1)。
lesson2-step-4 = 若三角形为顺时针，则翻转它们的符号，使两种绕序下内部都为正；三者都 > 0，或某一个恰为 0 且位于上边或左边时，中心被覆盖 (2.3)。屏幕 y 向上，而上边（三角形在其下方）正是写出的图像中位于上方的那条边。
lesson2-step-5 = 把边函数除以两倍面积得到 α, β, γ (2.2)；它们之和为 1，并能重建中心 (2.4)。接下来深度测试和着色器会用到它们。
lesson2-step-6 = 在第一个三角形之前，把深度缓冲清为 +∞，把颜色缓冲清为背景色 (2.6)。
lesson2-step-7 = 对每个被覆盖的像素，用屏幕权重对片元的 NDC z 插值 (3.4)，并与存储的 z 比较：更小时存下它和片元的颜色；否则丢弃该片元 (2.7)。
lesson2-step-8 = 在这一切之前，`prepare` 在裁剪空间中把每个三角形在穿过近平面 z + w = 0 处裁开 (2.11)；之后才除以 w，此时留下的每个角的 w 都为正。
lesson2-step-9 = 使用 Cull::Back 时，在扫描前丢弃屏幕绕序为顺时针（E_ab(c) < 0）的三角形 (2.10)；前向面互相重叠的地方仍然需要深度测试。
lesson2-step-10 = 注意精度：z_ndc (2.8) 向 +1 聚集，它的一个 f32 步长所对应的深度按 d²/n 增长 (2.9)；在场景允许的范围内把近平面放得尽量远。
lesson2-look-1 = 图 1：像素被填充，当且仅当它的中心点位于黄色边之内；三角形覆盖了方格的多少并不重要。
lesson2-look-2 = 图 1：在内部，α, β, γ 都 ≥ 0；在外部的像素上，有一个为负，就是中心越过的那条边所对应的那个。
lesson2-look-3 = 图 2：每个顶点是纯红、纯绿或纯蓝（α、β 或 γ = 1）；颜色线性地淡向对边，那里该坐标为 0。
lesson2-look-4 = 图 3：共享边上每个带圈的中心都是某一个三角形的颜色，即这条边对它而言是左边（或上边）的那个三角形。
lesson2-look-5 = 图 4：使用左上规则时内部处处计数为 1，没有红色，也没有带圈的空洞；朴素的 ≥ 0 测试把共享边覆盖两次，朴素的 > 0 测试让它空着。
lesson2-look-6 = 图 5：扫描访问包围盒中的每个像素；中心越过每条边时 E_bc, E_ca, E_ab 的符号翻转，只有三者都 > 0 时像素才被覆盖。
lesson2-look-7 = lesson2_painter.png: 每个三角形在一个角上压住下一个；无论画家按什么顺序画，最后画的那个总会盖住一个它不该盖住的角。深度测试在全部六种顺序下都正确。
lesson2-look-8 = lesson2_zbuffer.png: 缓冲从 +∞（石板灰）开始；T0 处处通过；T1 和 T2 恰好在更早、更近的三角形压在其上的地方被拒绝（红色）。
lesson2-look-9 = lesson2_depth_buffer.png: 在整个范围 [−1, 1] 上模型是同一种颜色——它的深度都挤在 +1 附近——只有在它自己的取值范围上形状才显现出来。
lesson2-look-10 = lesson2_z_precision.png: z_ndc 在近平面之后立即陡升；一个 f32 步长能分辨的深度按 d² 增长；墙只在远处透过海报显露出来，近平面 = 1 时则完全不会。
lesson2-look-11 = lesson2_clipping.png: 绿色四边形 a, b, q, p 恰好止于近平面；先做除法的三角形完全位于 a–b 下方，而真实的三角形在那里什么都没有。
lesson2-look-12 = lesson2_culling.png: 没有深度测试时，背面（红色）盖住了前向面；剔除去掉了背面，但在打开深度测试之前，内环仍然错误地重叠。

# mod.rs
lesson2-mod-run-1 = { $width } × { $height } 像素
lesson2-mod-run-2 = 文件中的三角形
lesson2-mod-run-3 = 实际绘制的块数（近平面裁剪后）
lesson2-mod-run-4 = 跳过的三角形
lesson2-mod-run-5 = 该模型
lesson2-mod-grid-scene-1 = 本课的三角形
lesson2-mod-shared-edge-scene-1 = 本课的两个三角形
lesson2-error-size-too-large = --size { $w }x{ $h } 对第 2 课的像素级图片来说太大；最多使用 2048x2048 像素
lesson2-error-scene-too-large = { $path }：{ $width }x{ $height } 对第 2 课的像素级图片来说太大；最多使用 2048x2048 像素，或用 --size 画得小一些
lesson2-number-scene = 场景
lesson2-number-image = 图像
# checkpoints.rs
lesson2-checkpoints-centroid_barycentrics_are_one_third-about = (2.2) 在重心处 α = β = γ = ⅓，两种绕序皆然
lesson2-checkpoints-barycentrics_sum_to_one-about = (2.2) 在内部和外部都有 α + β + γ = 1
lesson2-checkpoints-point_is_rebuilt_from_barycentrics-about = (2.4) α·a + β·b + γ·c 还原出 p
lesson2-checkpoints-top_left_rule_owns_top_and_left_edges-about = (2.3) 在写出的图像中，上边和左边上的中心算在内，下边和右边上的不算
lesson2-checkpoints-centre_on_an_edge_is_covered_by_exactly_one_triangle-about = (2.3) 图 3 共享边上的 12 个中心各被覆盖一次
lesson2-checkpoints-centres_on_vertices_are_covered_once-about = (2.3) 位于扇形或网格共享顶点上的中心被覆盖一次
lesson2-checkpoints-jittered_triangulated_grid_has_no_gaps_and_no_double_hits-about = (2.3) 抖动过的网格恰好铺满像素
lesson2-checkpoints-sliver_triangles_are_not_lost_or_doubled-about = (2.3) 扇形的 1000 个细三角形和条带的 400 个仍然铺满
lesson2-checkpoints-degenerate_triangles_cover_nothing-about = 零面积三角形被跳过，不点亮任何像素
lesson2-checkpoints-bounding_box_is_clamped_to_the_image-about = (2.5) 扫描的包围盒从不超出图像
lesson2-checkpoints-depth_buffer_starts_at_infinity_and_keeps_the_nearest-about = (2.6), (2.7) 清为 +∞；之后没有绘制的地方仍为 +∞，每处重叠保留更近的 z
lesson2-checkpoints-cyclic_triangles_are_drawn_correctly_in_every_submission_order-about = (2.7) 循环重叠的三个三角形：全部 6 种顺序得到同样正确的图
lesson2-checkpoints-painters_algorithm_fails_on_the_cyclic_overlap_in_every_order-about = 没有深度测试时，每种顺序都会把循环中的某个角画错
lesson2-checkpoints-ndc_z_of_known_view_depths_follows_the_hyperbola-about = (2.8) near 0.1, far 50：d = 0.1, 0.1996, 1, 10, 50 给出 z_ndc −1, 0, 0.8036, 0.9840, +1
lesson2-checkpoints-z_fighting_appears_far_away_and_a_farther_near_plane_removes_it-about = (2.9) 相距 2e-5 的两面墙：d = 20 之后超过 10% 发生冲突，5 之前低于 0.1%，near = 1 时几乎没有
lesson2-checkpoints-near_plane_clipping_cuts_at_t_and_dividing_first_flips_the_corner-about = (2.11) z + w = 6.6667, 6.6667, −4.4444；t = 0.6；p = (−0.3, 0.64, −1, 1), q = (0.9, 0.64, −1, 1)；a–b 下方什么都没有
lesson2-checkpoints-back_face_culling_drops_the_clockwise_triangles-about = (2.10) Cull::Back 只丢弃顺时针三角形；封闭网格看起来不变
lesson2-checkpoints-centroid-barycentrics-are-one-third-1 = 5 个三角形的重心（两种绕序、细长、1500 px 宽）；最差的 (α, β, γ) = ({ $x }, { $y }, { $z })
lesson2-checkpoints-centroid-barycentrics-are-one-third-2 = 在 (a + b + c)/3 处 α, β, γ 都必须是 ⅓。−⅓ 表示顺时针三角形的边函数除以了 |面积| 而不是有向面积；其他值表示 α 不是 E_bc(p)/E_bc(a)（a 的对边，除以两倍面积）。
lesson2-checkpoints-barycentrics-sum-to-one-1 = 5 个三角形周围 { $n } 个随机点（{ $outside } 个在外部）上的最大 |α + β + γ − 1|
lesson2-checkpoints-barycentrics-sum-to-one-2 = 只有三个边函数都除以同一个两倍面积 E_ab(c) = E_bc(a) = E_ca(b) 时，α + β + γ = 1 才成立；除以 |面积|、各除以不同的面积，或用了错误边的边函数，都会破坏它。
lesson2-checkpoints-point-is-rebuilt-from-barycentrics-1 = 在 5 个 8 到 1500 px 的三角形内外 { $n } 个随机点上的最大 |α·a + β·b + γ·c − p| /（三角形尺寸）（最差 { $worst_px } px）
lesson2-checkpoints-point-is-rebuilt-from-barycentrics-2 = 如果还原出的 p 被镜像或平移，说明坐标与顶点配错了：α 对应 a，是 E_bc(p)（a 的对边）除以两倍面积；β 对应 b (E_ca)，γ 对应 c (E_ab)。
lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-1 = { $name } { $hit }/6{ $v3 }
lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-2 = 矩形：点亮 { $v1 } 个，列 { $v2 }，屏幕行 { $v3 }
lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-3 = 每种边一个三角形，两种绕序，用 `draw` 画在 16×16 上，从写出的图像（行自上而下）读取；每条边穿过 6 个中心
lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-4 = 上边 6/6，下边 0/6，左边 6/6，右边 0/6；矩形点亮 35 个，列 2–8，屏幕行 3–7
lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-5 = 上下颠倒："上"是在图像行（y 向下）中判断的，而边函数用的是屏幕 y（向上）；上边是水平的，在屏幕上三角形位于它下方（y 更小处）。左右颠倒，或只有一种绕序失败：在判断上边/左边之前，没有按三角形的朝向翻转边的方向。
lesson2-checkpoints-centre-on-an-edge-is-covered-by-exactly-one-triangle-1 = 图 3：两个三角形（一个为顺时针）共享边 (2, 0)–(14, 12)，即 y = x − 2
lesson2-checkpoints-centre-on-an-edge-is-covered-by-exactly-one-triangle-2 = 1 条共享边，其上 12 个中心，12 个被覆盖一次，0 个像素被覆盖两次
lesson2-checkpoints-centre-on-an-edge-is-covered-by-exactly-one-triangle-3 = { $v1 } 条共享边，其上 { $centres } 个中心，{ $once } 个一次，{ $doubled } 个两次，{ $holes } 个空洞；{ $v6 } 个像素被覆盖两次
lesson2-checkpoints-centre-on-an-edge-is-covered-by-exactly-one-triangle-4 = 边函数恰为 0 的中心必须只归一个三角形：测试 `E > 0 || (E == 0 && 该边是上边或左边)`。`E >= 0` 把它给了两个三角形（重复覆盖），`E > 0` 谁都不给（空洞）。两个三角形还必须以同样的方式计算共享边（以同一端为起点），否则舍入误差会让两边得出不同结论。
lesson2-checkpoints-centres-on-vertices-are-covered-once-1 = 围绕中心 (8.5, 8.5) 的 8 个三角形组成的扇形，以及角点落在中心上的 4×3 方块，拆成 24 个三角形
lesson2-checkpoints-centres-on-vertices-are-covered-once-2 = 扇形中心 1；6 个内部顶点中心各 1；0 个像素被覆盖两次
lesson2-checkpoints-centres-on-vertices-are-covered-once-3 = 扇形中心 { $fan_count }；内部顶点 { $vertex_counts }；{ $v3 } 个像素被覆盖两次；方块内每个中心恰好一次：{ $inside_ok }
lesson2-checkpoints-centres-on-vertices-are-covered-once-4 = 位于顶点上的中心落在周围每个三角形的两条边上；只有两个平局（E = 0）都落在上边或左边时才算覆盖，这恰好只对一个三角形成立。0 或 2 次以上说明平局是用 `>=`/`>` 决定的，或者上边/左边的判断忽略了三角形的绕序。
lesson2-label-edge-top = 上边
lesson2-label-edge-bottom = 下边
lesson2-label-edge-left = 左边
lesson2-label-edge-right = 右边
# tiling.rs
lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-1 = 四分之一像素抖动，w = 1
lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-2 = 浮点抖动，w 在 [0.5, 3] 内
lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-3 = { $name }：{ $n } 个中心，{ $holes } 个空洞，{ $doubled } 次重复覆盖，{ $on_edge } 个恰在边上，绘制了 { $v6 } 个三角形
lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-4 = 64×64 上的两个 7×7 四边形网格（种子 2024），内部顶点抖动 ±1.5 px，四边形沿随机对角线拆分，绕序随机，经过 `prepare`
lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-5 = 每个网格内 3136 个中心上 0 个空洞、0 次重复覆盖（并且有一些中心恰在边上）
lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-6 = 沿抖动的共享边出现空洞或重复覆盖，说明两个三角形对落在公共边上（或在舍入误差范围内）的中心意见不一：从两侧以同样的方式计算共享边（同一个起点顶点，这样两边的值恰好互为相反数），并用左上规则裁决 E = 0 的平局。
lesson2-tiling-sliver-triangles-are-not-lost-or-doubled-1 = 围绕中心 (32.5, 32.5) 的 { $n } 个细条组成的扇形，边缘处宽 { $v2 } px，以及 { $m } 根宽 0.15 px 的细针组成的条带，在 64×64 上
lesson2-tiling-sliver-triangles-are-not-lost-or-doubled-2 = 内部全部 { $checked } 个中心各被覆盖一次；0 次重复覆盖；外部 0 个被覆盖
lesson2-tiling-sliver-triangles-are-not-lost-or-doubled-3 = 内部 { $checked } 个中心中 { $lost } 个丢失，{ $doubled } 次重复覆盖，外部 { $outside } 个被覆盖
lesson2-tiling-sliver-triangles-are-not-lost-or-doubled-4 = 细长三角形覆盖的中心很少，其中许多与边的距离在舍入误差以内：如果有些消失或重复，说明共享一条边的两个三角形对它的边函数算法不同（每条边用同一种设置，以同一端为起点），或者用了左上规则以外的平局规则来裁决 E = 0。
lesson2-tiling-degenerate-triangles-cover-nothing-1 = 4 个直线穿过中心的零面积三角形（三点共线、重复顶点、一个点、一个水平的扁三角形），画在 16×16 上
lesson2-tiling-degenerate-triangles-cover-nothing-2 = ScreenTriangle::new 拒绝 4 个中的 4 个；0 个片元；点亮 0 个像素；跳过 4 个
lesson2-tiling-degenerate-triangles-cover-nothing-3 = 拒绝 4 个中的 { $screen_none } 个；{ $fragments } 个片元；点亮 { $v3 } 个像素；跳过 { $v4 } 个（{ $degenerate } 个退化，{ $non_finite } 个非有限）
lesson2-tiling-degenerate-triangles-cover-nothing-4 = 在扫描之前拒绝两倍面积为 0（或非有限）的三角形：它的重心坐标会除以零 (NaN)，而 `E >= 0` 测试会点亮它所在直线上的像素。
lesson2-tiling-bounding-box-is-clamped-to-the-image-1 = 在 64×48 上：一个远大于图像的三角形，一个悬出左边缘的，一个完全在屏幕外的
lesson2-tiling-bounding-box-is-clamped-to-the-image-2 = { $want_huge }; { $want_partial }; None; 外部 0 个像素；扫描 = 暴力遍历
lesson2-tiling-bounding-box-is-clamped-to-the-image-3 = { $huge_box }; { $partial_box }; { $off_box }; 外部 { $outside_image } 个；扫描 { $scanned }，暴力遍历 { $brute }
lesson2-tiling-bounding-box-is-clamped-to-the-image-4 = 把 x₀ 限制到 0、x₁ 限制到 W − 1（不是 W）：min(W, …) 会多扫描图像之外的一列并越界写入。先收缩到中心：x₀ = ⌈min − ½⌉，x₁ = ⌊max − ½⌋；直接 floor/ceil 会多测试无用的一行一列，而空包围盒（x₀ > x₁）必须意味着不扫描。
# depth_checks.rs
lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-1 = 角 { $k } 像素 ({ $x }, { $y })：{ $got }（T{ $nearer } 的平面 { $want }）
lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-2 = 一个新的 { $v1 }×{ $v2 } 缓冲；然后把循环重叠的 T0、T1、T2 画进去
lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-3 = 起初每个深度都是 +∞ (2.6)；之后恰好在没有绘制的地方为 +∞，每个角上是更近的三角形的 z（±1e-5），约 −0.4，另一个为 +0.4
lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-4 = 新缓冲全为 +∞：{ $all_infinite }；未覆盖的像素仍为 +∞：{ $empty }；{ $v3 }
lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-5 = (2.6) 把深度缓冲清为 +∞ (f32::INFINITY)，而不是 0 或 1：清为 0 时，在相机那一半 NDC 之后没有片元能通过 z < 0；(2.7) 通过时存下片元的 z，否则保持缓冲不变。
lesson2-depth_checks-cyclic-triangles-are-drawn-correctly-in-every-submission-order-1 = 三个循环重叠的三角形（T0 压 T1 压 T2 压 T0），按 6 种顺序各画一次
lesson2-depth_checks-cyclic-triangles-are-drawn-correctly-in-every-submission-order-2 = 每种顺序下每个像素的胜者都相同；在角 k 处是三角形 k − 1（z 为 −0.4 对 +0.4）
lesson2-depth_checks-cyclic-triangles-are-drawn-correctly-in-every-submission-order-3 = 顺序 T{ $v1 } T{ $v2 } T{ $v3 }：与顺序 T0 T1 T2 相比有 { $d } 个像素不同；胜者错误的角 { $wrong }
lesson2-depth_checks-cyclic-triangles-are-drawn-correctly-in-every-submission-order-4 = 有深度测试时顺序不应有影响：如果有，说明测试不是 z < stored (2.7)——`<=` 让后画的三角形赢得平局，漏掉存储会一直与 +∞ 比较——或者存储的深度不是 NDC z
lesson2-depth_checks-painters-algorithm-fails-on-the-cyclic-overlap-in-every-order-1 = T{ $v1 }T{ $v2 }T{ $v3 } 错在 { $w }
lesson2-depth_checks-painters-algorithm-fails-on-the-cyclic-overlap-in-every-order-2 = 不做深度测试（每个片元都替换存储的那个）画循环重叠的三角形，全部 6 种顺序
lesson2-depth_checks-painters-algorithm-fails-on-the-cyclic-overlap-in-every-order-3 = 每种顺序至少错一个角：总有某个三角形画在了它本应位于其下的三角形之后
lesson2-depth_checks-painters-algorithm-fails-on-the-cyclic-overlap-in-every-order-4 = 画家算法的管线必须无条件覆盖（depth_test → true）；如果某种顺序结果正确，说明三角形已不再循环重叠（检查 z_at_corner：每个三角形在一个角上更近，在另一个角上更远）
lesson2-depth_checks-ndc-z-of-known-view-depths-follows-the-hyperbola-1 = 管线的透视投影 (1.5)，near 0.1，far 50，在观察深度 0.1, 10/50.1, 1, 10, 50 处
lesson2-depth_checks-ndc-z-of-known-view-depths-follows-the-hyperbola-2 = z_ndc = 1.0040080 − 0.2004008/d：−1, 0, 0.8036072, 0.9839679, +1；并能由 z 反求 d (2.8)
lesson2-depth_checks-ndc-z-of-known-view-depths-follows-the-hyperbola-3 = { $v1 }；由 z 反求的 d 误差在 { $back } 以内（相对）
lesson2-depth_checks-ndc-z-of-known-view-depths-follows-the-hyperbola-4 = z_ndc = (f + n)/(f − n) − 2fn/((f − n)·d) 是 (1.5) 的第三行除以 w = d：z 呈线性说明 w 不是 −z_view；near → +1 说明 M_ortho 的 z 缩放用了课上的符号 (1.9)
lesson2-depth_checks-z-fighting-appears-far-away-and-a-farther-near-plane-removes-it-1 = 墙前 2e-5 处的一张海报，二者都从深度 2 延伸到 50，先画墙，440×300，near 0.1 和 near 1
lesson2-depth_checks-z-fighting-appears-far-away-and-a-farther-near-plane-removes-it-2 = near 0.1：d < 5 处海报上不到 0.1% 露出墙，d ≥ 20 处超过 10%；near 1：露出墙的像素不到前者的 5%
lesson2-depth_checks-z-fighting-appears-far-away-and-a-farther-near-plane-removes-it-3 = near 0.1：{ $v1 }；near 1：{ $v2 }
lesson2-depth_checks-z-fighting-appears-far-away-and-a-farther-near-plane-removes-it-4 = z-fighting 来自远处 z_ndc 的舍入 (2.9)；完全没有冲突说明海报并不在前面（检查 GAP 和绘制顺序），在相机附近冲突说明深度不是以 f32 的 NDC z 用屏幕权重插值的 (3.4)
lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-1 = 一个模型
lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-2 = tutor 的资源文件缺失
lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-3 = 一个逆时针三角形及其反向；用课程相机在 160×160 上画的圆环
lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-4 = 逆时针的被绘制，顺时针的被剔除（用 Cull::None 时会绘制）；圆环上 { $back } 个顺时针三角形被剔除，图像不变（≤ 2 个像素）
lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-5 = ccw：{ $kept } 块，cw：{ $dropped }（Cull::None：{ $both }）；圆环：剔除 { $culled } 个，{ $differ } 个像素不同
lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-6 = (2.10) 当三角形的屏幕绕序为顺时针，即 y 向上时 E_ab(c) = area2 < 0，它就是背向的；剔除为正的那些会丢掉前向面，而在除以 w 之前测试，会把跨越 w = 0 的三角形判错
lesson2-depth_checks-near-plane-clipping-cuts-at-t-and-dividing-first-flips-the-corner-1 = 观察空间中 a = (−1.5, −0.8, −4), b = (1.5, −0.8, −4), c = (0.5, 1.6, 1)；视场角 90°，near 1，far 10；240×240
lesson2-depth_checks-near-plane-clipping-cuts-at-t-and-dividing-first-flips-the-corner-2 = a 和 b 处 z + w = 6.6667，c 处 −4.4444；t = 0.6；一个 4 角多边形，p = (−0.3, 0.64, −1, 1)，q = (0.9, 0.64, −1, 1)（±1e-5）；绘制结果在 a–b 下方不覆盖任何像素，先做除法的三角形在那里覆盖超过 1000 个
lesson2-depth_checks-near-plane-clipping-cuts-at-t-and-dividing-first-flips-the-corner-3 = z + w = { $v1 }, { $v2 }, { $v3 }；t = { $t }；多边形 { $polygon }；a–b 下方：裁剪后 { $right_below }，先除 { $wrong_below }
lesson2-depth_checks-near-plane-clipping-cuts-at-t-and-dividing-first-flips-the-corner-4 = (2.11) 先裁剪再做除法：d = z + w，从内侧的角算 t = d_a/(d_a − d_b)，在同一个 t 处切开位置和属性；除以负的 w 会让角穿过眼睛翻过去
# mistakes.rs
lesson2-mistakes-bary-suspects-1 = 权重轮换了：α 属于顶点 a，来自它的对边 E(b, c, p) (2.1)
lesson2-mistakes-bary-suspects-2 = 符号反了：每个边函数必须按 (2.1) 给出的方向取——α 来自 E(b, c, p) = (c − b) × (p − b)，β 来自 E(c, a, p)，γ 来自 E(a, b, p)——并除以 A = E(a, b, c)，而不是 −A
lesson2-mistakes-bary-suspects-3 = 除以了 |A|：对顺时针三角形，边函数和 A = E(a, b, c) 都是负的，所以要除以有符号的 A 而不是 |A|，这样 α, β, γ 在内部保持为正
lesson2-mistakes-bary-suspects-4 = 边函数没有除以两倍面积：α, β, γ = E/A 之和必须为 1 (2.2)
lesson2-mistakes-bary-suspects-5 = 除以了三角形的面积而不是两倍面积：A = E(a, b, c) 是面积的两倍，α, β, γ = E/A 之和为 1 (2.2)
lesson2-mistakes-bary-suspects-6 = α 和 β 互换了：α = E(b, c, p)/A 属于 a，β = E(c, a, p)/A 属于 b（每个权重来自其顶点的对边）
lesson2-mistakes-bary-suspects-7 = α 和 γ 互换了：α = E(b, c, p)/A 属于 a，γ = E(a, b, p)/A 属于 c（每个权重来自其顶点的对边）
lesson2-mistakes-bary-suspects-8 = β 和 γ 互换了：β = E(c, a, p)/A 属于 b，γ = E(a, b, p)/A 属于 c
lesson2-mistakes-bary-suspects-9 = 取了绝对值：权重是有符号的（在三角形外部为负），要除以有向面积
lesson2-mistakes-bary-hint-1 = α, β, γ 是 E(b, c, p)/A, E(c, a, p)/A, E(a, b, p)/A，其中 E(a, b, p) = (b − a) × (p − a)，这里 A = E(a, b, c) = { $a } (2.1), (2.2)：在 p 处是 { $v2 }
lesson2-mistakes-inside-hint-1 = 只有逆时针三角形被覆盖：当两倍面积 A 为负（顺时针）时，在测试前翻转边函数的符号——从背后看的模型是顺时针的
lesson2-mistakes-inside-hint-2 = 只有顺时针三角形被覆盖：你的测试要求内部的边函数为负，而这只对顺时针三角形成立；把它们乘以 A 的符号，使两种绕序下内部都为正
lesson2-mistakes-inside-hint-3 = 什么都没被覆盖，连重心也没有：在内部意味着三个边函数都与 A 同号，乘以该符号后三者都为正 (2.3)
lesson2-mistakes-inside-hint-4 = 边 b–c 之外的点被覆盖了：三个边函数必须都通过，而不是一个或两个 (2.3)
lesson2-mistakes-inside-hint-5 = 期望两种绕序下两个重心都被覆盖、b–c 之外的点都不被覆盖；你的回答是 { $v1 }, { $v2 }（重心）和 { $v3 }, { $v4 }（b–c 之外）：当三条边都有 E·sign(A) > 0 时像素被覆盖 (2.3)
lesson2-mistakes-coverage-suspects-1 = 恰在共享边上的中心被两个三角形都覆盖（重复覆盖）：平局，即边函数恰为 0，只在上边或左边上才算 (2.3)——常见原因是每条边都用 `>= 0`
lesson2-mistakes-coverage-suspects-2 = 恰在边上的中心没有被任何三角形覆盖（缝隙）：平局，即边函数恰为 0，在上边或左边上必须算 (2.3)——常见原因是每条边都用 `> 0`
lesson2-mistakes-coverage-suspects-3 = 水平边上的平局归给了下方的三角形：屏幕 y 向上、按逆时针走时，上边是水平且向左的 (b.x < a.x)；你的规则取了下边 (2.3)
lesson2-mistakes-coverage-suspects-4 = 斜边和竖直边上的平局归给了右侧的三角形：屏幕 y 向上、按逆时针走时，左边是向下的 (b.y < a.y)；你的规则取了向上的边 (2.3)
lesson2-mistakes-coverage-suspects-5 = 顺时针三角形上的平局归错了一侧：要在把边转成逆时针之后再判断它是不是上边或左边——A < 0 时把 a → b 与边函数的符号一起翻转 (2.3)
lesson2-mistakes-fan-hint-1 = 平局归给了错误的三角形：沿逆时针三角形的边 a → b 走，左边向下 (b.y < a.y)，上边水平向左 (b.y = a.y, b.x < a.x)，屏幕 y 向上 (2.3)；对顺时针三角形，把边的方向与它的符号一起翻转
lesson2-mistakes-fan-hint-2 = 远离边的中心也错了：先检查 inside_covers_both_windings
lesson2-mistakes-depth-hint-1 = 深度测试反了：NDC z 越小越近（近平面 → −1，远平面 → +1），所以 `z < stored` 胜出；`z > stored` 保留最远的表面，模型被画得里外颠倒
lesson2-mistakes-depth-hint-2 = 平局替换了存储的片元：用 z < stored，而不是 ≤，这样深度相等时先画的三角形保留该像素
lesson2-mistakes-depth-hint-3 = 比较了 |z|：NDC z 有符号，近平面处为 −1，所以 −0.2 比 0.6 近，−0.5 比 0.3 近——直接比较 z 本身
lesson2-mistakes-depth-hint-4 = 每个片元都替换存储的那个：这根本不是深度测试，最后画的三角形胜出
lesson2-mistakes-depth-hint-5 = 没有什么能胜过清空的缓冲：深度缓冲从 +∞ 开始，任何有限的 z 都更近
lesson2-mistakes-depth-hint-6 = 深度测试就是一次比较 z < stored_z：片元更近（z 更小）时为 true，平局时为 false，对清空的 +∞ 为 true
# practice.rs
lesson2-practice-task-barycentric = (2.1), (2.2) p 处的边函数除以两倍有向面积：α 来自 a 的对边，β 来自 b 的对边，γ 来自 c 的对边
lesson2-practice-task-inside = (2.3) p 是否被覆盖：两种绕序下都在三条边之内；在边上时仅当它是上边或左边
lesson2-practice-task-depth_test = NDC z 处的片元是否替换存储的那个：z 更小者胜出，平局保留存储的那个
lesson2-practice-start = 从边函数 E(a, b, p) = (b − a) × (p − a) = (b.x − a.x)(p.y − a.y) − (b.y − a.y)(p.x − a.x) 开始（glam：(b - a).perp_dot(p - a)）。barycentric（重心坐标）：α = E(b, c, p)/A，β = E(c, a, p)/A，γ = E(a, b, p)/A，其中 A = E(a, b, c)。inside：把三者乘以 A 的符号，使两种绕序下内部都为正；三者都 > 0，或某一个恰为 0 且在上边或左边上时算覆盖。depth_test：一次比较。
lesson2-practice-picture-caption = 由两种绕序的八个三角形组成的扇形，每条边都穿过像素中心，前面一个三角形、后面一个三角形，每个像素按你的 (α, β, γ) 着色；品红色标出被两个扇形三角形同时覆盖的中心。
lesson2-practice-barycentrics_at_the_vertices_centroid_and_a_point-about = (2.2) 在 a = (1, 1), b = (9, 2), c = (4, 8) 上：a 处为 (1, 0, 0)，重心处各为 ⅓，(5, 4) 处为精确值
lesson2-practice-barycentrics_of_a_clockwise_triangle_are_positive_inside-about = (2.2) 同一个三角形按顺时针列出，按它自己的顶点顺序给出同样的正权重
lesson2-practice-inside_covers_both_windings-about = (2.3) 重心在逆时针和顺时针三角形的内部；边之外的点不在
lesson2-practice-shared_edges_are_covered_exactly_once-about = (2.3) 在 8 个三角形的扇形上，正方形内的每个像素中心（许多恰在边上）都恰好被一个三角形覆盖
lesson2-practice-depth_test_keeps_the_nearer_fragment-about = NDC z 更小者胜出，平局保留存储的片元，任何值都胜过清空的 +∞
lesson2-practice-inside-covers-both-windings-1 = inside([{ $v1 }, { $v2 }, { $v3 }] ({ $v4 }), p = { $v5 })
lesson2-practice-shared-edges-are-covered-exactly-once-1 = [10.5, 38.5] × [4.5, 32.5] 上 8 个三角形的扇形，其中 4 个为顺时针；{ $on_edges } 个中心位于边上
lesson2-practice-shared-edges-are-covered-exactly-once-2 = 每个中心被覆盖的次数与参考实现相同（正方形内部一次，包括它的下边和左边）
lesson2-practice-shared-edges-are-covered-exactly-once-3 = { $v1 } 个中心被覆盖太多次 [{ $v2 }]，{ $v3 } 个太少 [{ $v4 }]
lesson2-practice-depth-test-keeps-the-nearer-fragment-1 = depth_test(z, stored)，对 (−0.5, 0.3), (0.3, −0.5), (0.2, 0.2), (0.999, +∞), (−0.2, 0.6)
lesson2-label-clockwise = 顺时针
lesson2-label-counter-clockwise = 逆时针
# scene.rs
lesson2-scene-load-1 = { $path }："triangles"（三角形列表）为空；至少给出一个 [v0, v1, v2]
lesson2-scene-load-2 = { $path }：它的 { $submitted } 个三角形都无法绘制（{ $skipped }）；检查是否有超出 f32 范围的数（大于 3.4e38）、零面积的三角形，或完全在视体 -w ≤ x, y, z ≤ w 之外的三角形（在眼睛后方，w < 0，总是在外部）
lesson2-scene-load-3 = { $path }：没有三角形落在 { $width }x{ $height } 的图像上；裁剪空间中的 x/w 和 y/w 必须与 [-1, 1] 有重叠
lesson2-scene-skip-summary-1 = 非有限（NaN、无穷大或超出 f32 范围）
lesson2-scene-skip-summary-2 = 退化（零面积）
lesson2-scene-skip-summary-3 = 在近平面之后
lesson2-scene-skip-summary-4 = 在远平面之外
lesson2-scene-skip-summary-5 = 在视体之外
lesson2-scene-skip-summary-6 = { $n } 个{ $what }
lesson2-scene-label-1 = 左上规则 (2.3)
lesson2-scene-label-2 = 朴素 E ≥ 0
lesson2-scene-label-3 = 朴素 E > 0
lesson2-scene-skip-summary-culled = 被剔除
lesson2-scene-skip-summary-none = 无
# grid.rs
lesson2-label-grid-panel = 包围盒 { $bw }×{ $bh } = { $area } 中覆盖 { $covered } 个 · 填充 = 中心在内部 (2.3) · 虚线 = 包围盒 (2.5)
lesson2-figure-grid-which-learner = { $scene } 的三角形 { $index }
lesson2-figure-grid-which-lesson = 本课的三角形
lesson2-figure-grid-cropped = ，裁剪为顶点 a 周围的像素 x { $x0 }–{ $x1 }, y { $y0 }–{ $y1 }
lesson2-figure-grid-caption = { $which }位于 { $width }×{ $height } 的图像上，每个像素画成 { $z }×{ $z } 的方格{ $cropped }。像素被覆盖（填充），当且仅当它的中心点用边函数 E_bc, E_ca, E_ab (2.1) 通过内部测试 (2.3)；虚线框是裁到图像内的包围盒 (2.5)，扫描只测试其中的像素。
lesson2-figure-grid-caption-small = 这里的方格太小，写不下 α β γ；图 5 逐个像素展示边函数的符号。
lesson2-figure-grid-caption-labelled = 在少数像素上写出了 α（上）、β（左下）、γ（右下）(2.2)：在内部都 ≥ 0 且和为 1；在外部，中心越过的那条边所对应的那个为负。
lesson2-number-grid-covered = 图 1：被覆盖的像素
lesson2-number-grid-box = 图 1：包围盒
lesson2-number-grid-box-value = { $bw } × { $bh } = { $area } 像素
lesson2-number-grid-share = 图 1：包围盒中被覆盖的比例
lesson2-number-grid-area = 图 1：三角形面积
lesson2-number-grid-area-value = { $area } px²（≈ 覆盖数）
lesson2-figure-grid-title = 哪些像素中心在内部：放大的像素网格上的边函数
# shading.rs
lesson2-shading-figure-1 = 图 2
lesson2-shading-figure-2 = 图 2：绘制的片元
lesson2-shading-figure-3 = 图 2：最大 |α + β + γ − 1|
lesson2-shading-figure-4 = 图 2：最大 |α·a + β·b + γ·c − p| (2.4)
lesson2-shading-figure-5 = { $n } 个中心上 { $rebuild_err } px
lesson2-shading-figure-6 = a：α = 1（红）
lesson2-shading-figure-7 = b：β = 1（绿）
lesson2-shading-figure-8 = c：γ = 1（蓝）
lesson2-shading-figure-9 = 重心：α{ $v1 } β{ $v2 } γ{ $v3 }
lesson2-shading-figure-10 = 图 2：重心处的重心坐标
lesson2-shading-figure-11 = 图 2：p = .2a + .5b + .3c 的重心坐标
lesson2-shading-figure-12 = 你场景中的三角形，每一个都
lesson2-shading-figure-13 = 本课的三角形
lesson2-shading-figure-14 = { $which }由光栅化器以 { $width }×{ $height }{ $v4 } 绘制，每个像素的颜色设为它的 (α, β, γ) (2.2)：红 = α，绿 = β，蓝 = γ。每个顶点是纯红、纯绿或纯蓝；沿着某顶点的对边，它的坐标为 0，所以那里缺少这种颜色；重心是灰色 (⅓, ⅓, ⅓)。带圈的点 p 是按 .2a + .5b + .3c 构造的，库计算出的重心坐标还原出了这些权重 (2.4)。
lesson2-shading-figure-15 = (α, β, γ) 作为（红、绿、蓝）
lesson2-shading-figure-16 = 重心坐标显示为颜色
lesson2-figure-barycentric-shown = （放大 { $zoom }× 显示）
# shared.rs
lesson2-shared-legend-panel-1 = 0 个片元：未覆盖
lesson2-shared-legend-panel-2 = 1 个片元：覆盖一次
lesson2-shared-legend-panel-3 = 2 个片元：重复覆盖
lesson2-shared-legend-panel-4 = 3 个或更多片元
lesson2-shared-legend-panel-5 = 恰在共享边上的中心
lesson2-shared-legend-panel-6 = … 两者都未覆盖：空洞
lesson2-shared-figures-1 = 没有两个三角形共享边：无需分配
lesson2-shared-figures-2 = 共享边上 { $v1 } 个中心：{ $v3 } 个覆盖一次 · { $v4 } 个两次 · { $v5 } 个空洞
lesson2-shared-figures-3 = 你的场景（{ $name }）
lesson2-shared-figures-4 = 两个三角形 T0 和 T1（顺时针绕序）共享从 (2, 0) 到 (14, 12) 的边；它位于 y = x − 2 上，所以恰好穿过 12 个像素中心
lesson2-shared-figures-5 = { $which }。每个像素填充为覆盖它的三角形的颜色；白圈标出恰在共享边上的中心（边函数为 0.0）。按左上规则 (2.3)，每个这样的中心只有一个归属：{ $v2 }。
lesson2-shared-figures-6 = 这个场景中没有两个三角形共享边（相同的两个屏幕顶点），所以无需分配；试试 assets/scenes/two_triangles.json。
lesson2-shared-figures-7 = 它们都归 T0，对 T0 而言这条边是左边（T0 在它右侧）；对 T1 而言同一条边是右边。
lesson2-shared-figures-8 = 共享边：边上每个中心恰好只有一个归属
lesson2-shared-figures-9 = 共享边
lesson2-shared-figures-10 = 恰在共享边上的中心
lesson2-shared-figures-11 = … 恰好覆盖一次（左上规则）
lesson2-shared-figures-12 = { $v1 }：{ $v2 } 个两次，{ $v3 } 个空洞
lesson2-shared-figures-13 = 整幅图像，左上规则
lesson2-shared-figures-14 = 所有三角形在每个像素上的片元数，不做深度测试。左上规则 (2.3)：共享边上的每个中心计数一次，任何地方计数两次的像素有 { $v1 } 个{ $v2 }。朴素的 E ≥ 0 测试（三个边函数都 ≥ 0）把这些中心同时给了两个三角形：{ $v3 } 次重复覆盖，混合或深度相等时会显示为接缝。朴素的 E > 0 测试两边都不给：{ $v4 } 个空洞（红圈），也就是网格上的裂缝。朴素测试只在本课中为这幅图而写。
lesson2-shared-figures-15 = 共享边
lesson2-shared-figures-16 = 恰在共享边上的中心
lesson2-shared-figures-17 = … 左上规则下覆盖一次
lesson2-shared-figures-18 = … 朴素 E ≥ 0 下覆盖两次
lesson2-shared-figures-19 = … 朴素 E > 0 下未覆盖（空洞）
lesson2-shared-figures-20 = 任何地方被覆盖两次的像素（左上规则）
lesson2-shared-figures-21 = 每个像素的片元数：左上规则与两种朴素测试对比
lesson2-shared-owner-tally-1 = T{ $k } 中 { $n } 个
lesson2-shared-fragment-counts-1 = 片元，左上规则（被覆盖的像素，各一次）
lesson2-shared-fragment-counts-2 = { $right }（= { $v2 } 个像素 + { $v3 } 次第二次覆盖）
lesson2-shared-fragment-counts-3 = 片元，朴素 E ≥ 0
lesson2-shared-fragment-counts-4 = { $inclusive } = { $right } + 共享边上 { $v3 } 次第二次覆盖 + 非上边非左边的外边上 { $outer_extra } 个中心
lesson2-shared-fragment-counts-5 = 片元，朴素 E > 0
lesson2-shared-fragment-counts-6 = { $strict } = { $right } − 共享边上 { $v3 } 个空洞 − 外侧上边或左边上 { $outer_lost } 个中心
lesson2-shared-figures-2-edges = 共享边上 { $v1 } 个中心：{ $v3 } 个覆盖一次 · { $v4 } 个两次 · { $v5 } 个空洞
lesson2-figure-shared-edge-no-owners = 这里没有
lesson2-label-legend = 图例
lesson2-figure-counts-overlap = （在你的三角形互相重叠的地方，那不是共享边）
# scan.rs
lesson2-scan-frame-1 = E_bc { $v1 }, E_ca { $v2 }, E_ab { $v3 }
lesson2-scan-figure-1 = 包围盒 (2.5)：{ $bw } × { $bh } = { $total } 个待测像素
lesson2-scan-figure-2 = 像素 ({ $x }, { $y })：E_bc { $v3 }, E_ca { $v4 }, E_ab { $v5 } → { $v6 } { $covered_so_far }/{ $total }
lesson2-scan-figure-3 = 第 { $y } 行
lesson2-scan-figure-4 = 第 { $y }–{ $last } 行
lesson2-scan-figure-5 = { $rows }（共 { $y0 }–{ $y1 }）完成：已覆盖 { $covered_so_far }/{ $total } 像素
lesson2-scan-figure-6 = 完成：{ $total } 个中覆盖 { $covered_total } 个（{ $share } %）
lesson2-scan-figure-7 = 每帧一个像素
lesson2-scan-figure-8-one = 每帧 1 行
lesson2-scan-figure-8 = 每帧 { $rows_per_frame } 行
lesson2-scan-figure-9 = 包围盒扫描，逐步演示（动画）
lesson2-scan-figure-10 = 扫描访问裁到图像内的包围盒 (2.5) 中的每个像素，从最下面一行开始，从左到右，{ $mode }。{ $v2 }对每个像素，它在中心计算 E_bc, E_ca, E_ab (2.1)，顺时针三角形翻转符号使内部为正；只有三者都 > 0（或在上边或左边上 = 0，2.3）时像素才被覆盖（蓝色）；测试未通过的像素变为灰色。状态行给出至今被覆盖的像素数 / 包围盒中的全部像素数。
lesson2-scan-figure-11 = 测试的像素
lesson2-scan-figure-12 = 覆盖的像素
lesson2-scan-figure-13 = GIF 大小
lesson2-scan-figure-14 = { $v1 } kB
lesson2-label-scan-in = 内
lesson2-label-scan-out = 外
lesson2-figure-scan-by-pixel = 当前像素带圈（绿：覆盖，红：未覆盖），它的三个符号写在旁边和画面上方。
lesson2-figure-scan-by-rows = 包围盒太大，无法逐个像素展示，所以每帧完成若干行。
lesson2-number-scan-frames = 帧数
# zbuffer.rs
lesson2-zbuffer-depth-labels-1 = T{ $front } { $v2 } < T{ $back } { $v4 }
lesson2-zbuffer-painter-figure-1 = T{ $nearer } 更近
lesson2-zbuffer-painter-figure-2 = 画家算法 T{ $v1 }, T{ $v2 }, T{ $v3 }：{ $bad } px 错误
lesson2-zbuffer-painter-figure-3 = 深度测试 (2.7)，任意顺序
lesson2-zbuffer-painter-figure-4 = 三角形轮廓
lesson2-zbuffer-painter-figure-5 = 画家算法画错的角
lesson2-zbuffer-painter-figure-6 = 画家算法为何失败：循环重叠的三个三角形
lesson2-zbuffer-painter-figure-7 = 每个三角形是一个长楔形，底部远（z = { $v1 }），尖端近（z = { $v2 }），所以 T0 在一个角上压住 T1，T1 在下一个角上压住 T2，T2 在第三个角上压住 T0。画家算法从后往前画，让最后画的三角形胜出；这里根本没有"后面"可以开始：三者的平均深度相同（{ $v3 }），无论什么顺序，总有三角形画在它本应位于其下的三角形之后并把它盖住。左图和中图：六种顺序中的两种，在带圈的角上出错。6 种顺序中{ $v4 }失败，错在 { $v5 } 个角，错误像素 { $least }–{ $worst } 个。右图：深度缓冲在每个像素上保留最近的片元 (2.7)，全部 6 种顺序得到{ $v8 }相同的图像。标注：每个角上两个三角形的 NDC z（越小越近），由 z = 0.6 − 1.2·s 得到，s 是从底部到尖端所走过的比例：s = 5/6 得 −0.4，s = 1/6 得 +0.4。
lesson2-zbuffer-painter-figure-8 = 画家：画错某个角的顺序
lesson2-zbuffer-painter-figure-9 = 6 种中 { $v1 } 种
lesson2-zbuffer-painter-figure-10 = 画家：每种顺序的错误像素
lesson2-zbuffer-painter-figure-11 = 深度缓冲：不同顺序之间不同的像素
lesson2-zbuffer-steps-figure-1 = 每个深度都是 +∞
lesson2-zbuffer-steps-figure-2 = (2.6) 清空：z_buf = +∞
lesson2-zbuffer-steps-figure-3 = T{ $k } { $v2 } 对存储的 { $v3 }（T{ $other }）：{ $verdict }
lesson2-zbuffer-steps-figure-4 = (2.7) + T{ $k }：存储 { $replaced } 个，拒绝 { $v3 } 个
lesson2-zbuffer-steps-figure-5 = +∞：已清空，尚未绘制
lesson2-zbuffer-steps-figure-6 = z = −0.6，尖端（近）
lesson2-zbuffer-steps-figure-7 = z = +0.6，底部（远）
lesson2-zbuffer-steps-figure-8 = 片元被拒绝：z ≥ 存储值，缓冲不变
lesson2-zbuffer-steps-figure-9 = 刚画的三角形
lesson2-zbuffer-steps-figure-10 = T{ $k }：片元 = 写到 +∞ 上 + 替换更远的 + 被拒绝
lesson2-zbuffer-steps-figure-11 = 深度缓冲，逐步演示：清为 +∞、比较、替换
lesson2-zbuffer-steps-figure-12 = 按 T0、T1、T2 顺序绘制循环重叠三角形后的缓冲，显示为图像：NDC z 经色条的颜色映射（近处暗，远处亮），+∞ 为石板灰。(2.6) 在第一个三角形之前每个深度都是 +∞，所以 T0 的片元全部通过。(2.7) 之后的每个片元都与其像素上存储的深度比较：更近（z 更小）就替换它（以及它的颜色）；否则被丢弃，缓冲保持原值（红色）。T1 在从 T0 尖端下方经过的地方被拒绝；T2 替换了 T0 的底部，并在 T1 尖端下方被拒绝。标注给出了每个角上测试所比较的两个深度。每个三角形的片元就是它覆盖的像素：被存储的加上被拒绝的。
lesson2-figure-painter-all = 全部
lesson2-figure-painter-not-all = 并非全部
lesson2-figure-painter-exactly = 完全
lesson2-figure-painter-not-quite = 并不完全
lesson2-number-painter-some = 有一些
lesson2-label-zbuffer-replaces = 替换
lesson2-label-zbuffer-rejected = 拒绝
# depth.rs
lesson2-depth-buffer-figure-1 = 整个 [−1, 1] 上的 z_ndc
lesson2-depth-buffer-figure-2 = 其自身范围上的 z_ndc
lesson2-depth-buffer-figure-4 = 由 z_ndc 反求的 d，(2.8)
lesson2-depth-buffer-figure-5 = +∞：已清空 (2.6)，无片元
lesson2-depth-buffer-figure-6 = 色条最小值：最近
lesson2-depth-buffer-figure-7 = 最大值：最远
lesson2-depth-buffer-figure-8 = 把深度缓冲显示为图像
lesson2-depth-buffer-figure-9 = { $name } 用课程的相机绘制（眼睛距离 10 个单位，near { $n }，far { $f }），每个像素保留最近片元的 NDC z。左：颜色映射覆盖整个范围 [−1, 1] 的缓冲：模型是一片单色，因为它所有的深度都在 [{ $z_lo }, { $z_hi }] 内，只占范围的 { $spread }%，被双曲线 (2.8) 挤向 +1。中：同样的值在它们自己的范围上显示出形状。右：每个 z 反求回观察深度 d = 2fn/((f + n) − z·(f − n))，{ $d_lo } 到 { $d_hi } 个单位：缓冲保存的信息足以恢复它。石板灰：+∞，即清除值，没有三角形绘制的地方。
lesson2-depth-buffer-figure-10 = 深度缓冲：有片元的像素
lesson2-depth-buffer-figure-11 = { $v2 } 中的 { $covered }
lesson2-depth-buffer-figure-12 = 深度缓冲：z_ndc 范围
lesson2-depth-buffer-figure-13 = [{ $z_lo }, { $z_hi }]（[−1, 1] 的 { $spread }%）
lesson2-depth-buffer-figure-14 = 深度缓冲：观察深度范围
lesson2-depth-buffer-figure-15 = [{ $d_lo }, { $d_hi }]
lesson2-depth-band-text-1 = d { $lo }–{ $hi }：{ $n } 个中 { $w } 个
lesson2-depth-precision-figure-1 = 观察深度 d = −z_view
lesson2-depth-precision-figure-2 = z_ndc，near { $n }，far { $f } (2.8)
lesson2-depth-precision-figure-3 = d = { $v2 } 处 z = { $z }
lesson2-depth-precision-figure-4 = 观察深度 d = −z_view
lesson2-depth-precision-figure-5 = d 从 { $n } 到 { $zoom_to } 的 z_ndc (2.8)
lesson2-depth-precision-figure-6 = d = { $v1 } 处 z = 0
lesson2-depth-precision-figure-7 = d = { $v1 } 处 z = 0.9
lesson2-depth-precision-figure-8 = 观察深度 d = −z_view
lesson2-depth-precision-figure-9 = Δd：z_ndc 的一个 f32 步长对应的深度
lesson2-depth-precision-figure-10 = near { $n }（课程的）
lesson2-depth-precision-figure-11 = near 1
lesson2-depth-precision-figure-12 = (2.8) z_ndc 与观察深度
lesson2-depth-precision-figure-13 = 放大：d 从 { $n } 到 { $zoom_to }
lesson2-depth-precision-figure-14 = (2.9) z 的一个 f32 步长能分辨什么
lesson2-depth-precision-figure-15 = near { $n }：墙透了出来（{ $v2 } px）
lesson2-depth-precision-figure-16 = near 1：{ $v1 } px
lesson2-depth-precision-figure-17 = 海报，后画，应当挡住墙
lesson2-depth-precision-figure-18 = 墙，在其后 2e-5：露出 = z-fighting
lesson2-depth-precision-figure-19 = z_ndc 与深度不成线性：远处的精度与 z-fighting
lesson2-depth-precision-figure-20 = 左上：观察深度 d 处一点的 NDC z，经过管线的投影变换，使用课程的 near { $n } 和 far { $f }。它就是 (2.8)，一条双曲线：[−1, 1] 的一半在 d = { $d0 } 时就已用掉，d = { $d9 } 时达到 z = 0.9，d = { $d99 } 时达到 0.99；更远的一切共享最后的 1%。中上：同一条曲线在 d 到 { $zoom_to } 为止的部分，它的上升全都发生在这里。右上：f32 的 z 的一个步长所对应的深度差 (2.9)：它按 d² 增长，near { $n } 时在 d = { $f } 处达到 { $v7 }；把近平面移到 1 会让它精细约十倍。下：一张红色海报位于蓝色墙前 { $GAP } 处，二者在右侧都从深度 2 延伸到 50，先画墙。在两个深度之差小于 z 的舍入误差的地方，测试 (2.7) 随机选择，墙就透了出来（z-fighting）：每个海报像素中露出墙的像素，near { $n } 时：{ $v12 }；near 1 时：{ $v13 }。
lesson2-depth-precision-figure-21 = d 处 z_ndc = 0（near { $n }，far { $f }）
lesson2-depth-precision-figure-22 = { $d0 } = 2fn/(f + n)
lesson2-depth-precision-figure-23 = d 处 z_ndc = 0.9
lesson2-depth-precision-figure-24 = d 处 z_ndc = 0.99
lesson2-depth-precision-figure-25 = d = { $f }、near { $n } 时一个 f32 步长的 Δd
lesson2-depth-precision-figure-26 = d = { $f }、near 1 时一个 f32 步长的 Δd
lesson2-depth-precision-figure-27 = z-fighting，near { $n }（海报 px 中墙的 px）
lesson2-depth-precision-figure-28 = z-fighting，near 1
# clipping.rs
lesson2-clipping-top-view-1 = 近平面 d = n = 1
lesson2-clipping-top-view-2 = c（d = −1，在后方）
lesson2-clipping-figure-1 = c/w = ({ $x }, { $y })：在图像下方
lesson2-clipping-figure-2 = 俯视图：x 横向，深度 d = −z_view 向上
lesson2-clipping-figure-3 = 先在裁剪空间中裁剪，再做除法
lesson2-clipping-figure-4 = 先除以 w：{ $below } px 错误
lesson2-clipping-figure-5 = 近平面前方的部分（被绘制）
lesson2-clipping-figure-6 = 整个三角形
lesson2-clipping-figure-7 = 近平面 z + w = 0
lesson2-clipping-figure-8 = 先做除法：c 穿过眼睛翻转
lesson2-clipping-figure-9 = 在近平面处裁剪，在除法之前
lesson2-clipping-figure-10 = 一个三角形，a 和 b 在相机前方 4 个单位，c 在相机后方 1 个单位（视场角 90°，near 1，far 10）。在裁剪空间中它到近平面的距离 z + w 在 a 和 b 处为 { $v1 }，在 c 处为 { $v2 }（= (20/9)·(d − 1)，深度分别为 4 和 −1）。裁剪器 (2.11) 保留 a 和 b，并在 z + w = 0 处切开边 c–a 和 b–c：t = { $v3 }/({ $v4 } + { $v5 }) = { $v6 }，即从 a 到 c 走过的比例，从 b 出发也一样：p = ({ $v7 }, { $v8 }) 和 q = ({ $v9 }, { $v10 })，w = 1，位于近平面上。左：俯视图；绿色四边形 a, b, q, p 就是被绘制的部分，由 prepare 扇形拆成 { $pieces } 块，{ $fragments } 个像素。中：共享光栅化器画出的图像。右：先做除法会把 c 放到 c/w = ({ $v13 }, { $v14 })——w = −1 让它穿过眼睛翻到另一侧——三角形 a, b, c/w 在 a–b 下方覆盖 { $below } 个像素，而真实的三角形在那里什么都没有。
lesson2-clipping-figure-11 = 裁剪：a, b, c 处的 z + w
lesson2-clipping-figure-12 = 裁剪：a → c 与 b → c 上的 t
lesson2-clipping-figure-13 = { $v1 } 和 { $v2 }
lesson2-clipping-figure-14 = 裁剪：裁剪后多边形的角数
lesson2-clipping-figure-15 = 裁剪：绘制的像素，裁剪 / 先除
lesson2-clipping-figure-16 = 裁剪：先除时 a–b 下方的像素
lesson2-label-clipping-eye = 眼睛
# culling.rs
lesson2-culling-winding-diagram-1 = 逆时针：E_ab(c) > 0，正面，绘制
lesson2-culling-winding-diagram-2 = 顺时针：E_ab(c) < 0，背面，剔除
lesson2-culling-figure-1 = 不剔除，无深度测试：最后画的胜出
lesson2-culling-figure-2 = Cull::Back，无深度测试：{ $wrong_without_depth } px 错误
lesson2-culling-figure-3 = Cull::Back 加深度测试 (2.7)
lesson2-culling-figure-4 = 屏幕上的绕序（y 向上）
lesson2-culling-figure-5 = 正面：屏幕上逆时针
lesson2-culling-figure-6 = 背面：顺时针
lesson2-culling-figure-7 = 背面剔除：屏幕上的绕序
lesson2-culling-figure-8 = { $name } 用课程的相机绘制，{ $v2 } 个三角形；每个像素按它所显示的三角形的绕序着色（再按法线明暗处理，以便看清形状）。网格中每个三角形从外面看都是逆时针列出的，所以在屏幕上，朝向相机的三角形 a → b → c 为逆时针，它的 E_ab(c)（两倍有向面积，(2.2) 的分母）为正；背向的为顺时针 (2.10)。左上：全部绘制，无深度测试——后画的背面盖住了前向面。右上：Cull::Back 在扫描前丢弃 { $culled } 个顺时针三角形，去掉了所有背面，但在前向面互相重叠的地方（内环）仍有 { $wrong_without_depth } 个像素错误，所以剔除不能代替深度测试。左下：两者都用；它与只用深度测试相比有 { $same } 个像素不同，扫描 { $fragments } 个片元而不是 { $fragments2 } 个。
lesson2-culling-figure-9 = 剔除：三角形
lesson2-culling-figure-10 = 剔除：前向（逆时针）
lesson2-culling-figure-11 = 剔除：被 Cull::Back 丢弃
lesson2-culling-figure-12 = 剔除：扫描的片元，剔除 / 不剔除
lesson2-culling-figure-13 = 剔除：与只用深度测试相比不同的像素
