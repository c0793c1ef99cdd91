# 第 3 课：朴素插值与透视校正插值（lessons/lesson3_interpolation/）。
lesson3-title = 朴素插值与透视校正插值
lesson3-in-one-line = 对透视下看到的三角形，屏幕空间的重心坐标是错误的权重；除以 w 之后才正确。
lesson3-formula-3_1-meaning = 朴素（屏幕空间）插值：把屏幕空间的重心坐标直接用在顶点值上。只有三个 w 相等时才正确。
lesson3-formula-3_2-meaning = 透视校正插值：用屏幕权重对 f/w 和 1/w 插值，再相除。wi 是顶点 i 在裁剪空间中的 w，即它在观察空间中的深度 −z_view：沿观察轴在相机前方多远（不是到眼睛的距离）。
lesson3-formula-3_3-meaning = 像素处的观察深度。它是 (3.2) 分母的倒数，所以校正后的权重是 Z·(α/w0, β/w1, γ/w2)，且和为 1。注意配对：作业的学生笔记里流传的写法 Z = 1/(α/w[2] + β/w[1] + γ/w[0]) 把 α 除以了顶点 2 的 w；当 w = (1, 2, 4)、(α, β, γ) = (0.5, 0.3, 0.2) 时，它给出 2.105 而不是 1.429，在顶点 0 处给出 4 而不是 1。
lesson3-formula-3_4-meaning = zi 是顶点 i 的 NDC z。NDC z 等于 A + B/w：已经除过 w，并且像 1/w 一样在屏幕上是仿射的，所以普通的屏幕权重就能精确地对它插值；深度测试用的就是它。
lesson3-formula-3_5-meaning = (3.2) 为什么成立：在透视下看到的三角形上，1/w 和 f/w（f 是三角形上任意仿射的量）对屏幕 x、y 是仿射的，而 f 和 w 本身不是。(3.6) 对 1/w 给出了证明；对 f，在平面上写 f = E·x + F·y + G·w + H，再同样除以 w。
lesson3-formula-3_6-meaning = (3.5) 的推导：三角形位于一个平面内，平面方程对裁剪坐标 x、y、w 是线性的；方程两边除以 w 后剩下 x/w = x_ndc 和 y/w = y_ndc，所以 1/w 在 NDC 中是仿射的，视口变换 (1.6) 使它在屏幕上仍是仿射的。这和相似三角形是一回事：远一倍的点在屏幕上只移动一半。
lesson3-summary = 光栅化在每个像素中心求出屏幕空间的重心坐标 (α, β, γ)（第 2 课）。对屏幕上的三角形它们是正确的权重，但对三维空间中的三角形不是：透视除法把三角形较远的部分压扁了，屏幕上相等的步长在表面上并不相等。用屏幕权重混合顶点属性 (3.1)，会让纹理在每条三角形边上弯折。修正方法是除以 w：1/w 和 f/w 在屏幕上是仿射的 (3.5)，所以对它们插值再相除 (3.2)；同一个分母还给出观察深度 Z (3.3)。NDC z 是例外：它已经除过 w，在屏幕上是仿射的，所以深度测试使用普通的屏幕权重 (3.4)。（推导参考 Kok-Lim Low 的 "Perspective-Correct Interpolation"（2002），以及课程论坛上关于作业 3 插值的讨论。）本课用两种方式给一个掠射角下的棋盘格贴纹理，用光线与平面求交得到的精确答案衡量两者，并回答课程论坛上的问题：观察空间中的着色位置是否也需要透视校正插值。
lesson3-step-1 = 像第 2 课那样光栅化：在每个被覆盖的像素中心，由边函数得到屏幕空间的 (α, β, γ)。课程框架里有个陷阱：insideTriangle(int x, int y) 以整数像素坐标调用，所以测试的是像素的角点，而不是中心 (x + 0.5, y + 0.5)；画面会因此偏移半个像素，重心坐标也成了角点的重心坐标。
lesson3-step-2 = 保留透视除法 (1.7) 中每个顶点的 1/w。除完之后不要丢掉 w：GAMES101 中三角形的 Triangle::toVector4() 返回 w = 1，这会悄悄地把 (3.2) 变成 (3.1)。
lesson3-step-3 = 用屏幕权重插值得到的 z_ndc 做深度测试 (3.4)。
lesson3-step-4 = 算出 (α/w0, β/w1, γ/w2)；它们的和是 1/Z (3.3)。
lesson3-step-5 = 校正后的权重是 Z·(α/w0, β/w1, γ/w2) (3.2)，和为 1。用它们对 uv、法线、颜色和观察空间位置插值。
lesson3-step-6 = 与真值对比：把像素中心的光线经逆投影变换和逆视图变换投回去，与平面求交，再把 uv 和深度与交点比较。
lesson3-look-1 = 图 1：朴素插值的棋盘格线在对角线（两个三角形相接处）处折弯，格子也不随距离变小；校正后的线在整个四边形上笔直。
lesson3-look-2 = 图 2：朴素插值的误差在四个角上为零，沿对角线最大——对角线是从最近的角到最远的角的那条边。
lesson3-look-3 = 图 3：沿一行和一列，朴素插值的 u 在每个三角形内是直线，在对角线处折弯；校正后的 u 落在精确的光线–平面点上，沿列随它们一起弯曲。
lesson3-look-4 = 图 4：沿这一列，Z 和 u 是弯的，而 1/Z 和 u/Z 是直的：这就是校正要除以 w 的原因 (3.5)，由平面方程推出 (3.6)。
lesson3-look-5 = 图 5：Z 随距离平滑增大，与光线–平面深度的差只有浮点舍入；对 w 本身做朴素插值会差几十个百分点；z_ndc 不需要校正，并向 +1 聚集。
lesson3-look-6 = 图 6：在细分得很密的模型上，两种着色最多相差约 1/255，但朴素插值的着色点偏离了像素的光线。
lesson3-look-7 = 图 7：在两个大三角形上，朴素插值的着色点偏离很远，四边形上的光斑落到了错误的位置。

# 运行的关键数值（mod.rs）
lesson3-run-run-1 = 模型
lesson3-run-run-2 = 图像尺寸
lesson3-run-run-3 = 四边形覆盖的像素
lesson3-run-run-4 = { $v1 }×{ $v2 } 纹素
lesson3-run-run-5 = 朴素插值的 uv 误差，最大 (3.1)
lesson3-run-run-6 = { $v1 } uv = { $v2 } 纹素
lesson3-run-run-7 = 朴素插值的 uv 误差，平均 (3.1)
lesson3-run-run-8 = { $v1 } uv = { $v2 } 纹素
lesson3-run-run-9 = 校正后的 uv 与光线–平面的误差，最大 (3.2)
lesson3-run-run-10 = { $v1 } uv
lesson3-run-run-11 = 观察深度 Z 与光线–平面的最大相对误差 (3.3)
lesson3-run-run-12 = 把朴素的 α·w0+β·w1+γ·w2 当深度，最大相对误差
lesson3-run-run-13 = z_ndc 与光线–平面的误差，最大 (3.4)
lesson3-run-run-14 = 校正后的权重：最大 |和 − 1|
lesson3-run-run-15 = plane.obj 的 512 个三角形上朴素插值的 uv 误差，最大
lesson3-run-run-16 = { $v1 } uv
lesson3-run-run-17 = { $name }（{ $v2 } 个三角形）
lesson3-run-run-18 = --scene 是第 2 课的输入；第 3 课渲染自己的平面，忽略它

# 图（figures.rs、lines.rs）：标题、说明、图中的标注、数值
lesson3-label-naive-uv = 朴素插值 (3.1)：α·uv0 + β·uv1 + γ·uv2
lesson3-label-corrected = 透视校正插值 (3.2)
lesson3-label-naive-plane-obj = 朴素插值，plane.obj（512 个三角形）
lesson3-figure-checkers-title = 掠射角下的棋盘格：朴素插值与透视校正插值
lesson3-figure-checkers-caption = 同样的两个三角形（虚线：它们的边；圆点：角点及其裁剪空间 w = −z_view，即在相机前方的深度），分别用 (3.1) 和 (3.2) 插值的 uv 贴上纹理。朴素插值时每个三角形都做仿射映射：棋盘格线在三角形内保持笔直，越过对角线时折弯，格子也不随距离变小。除以 w 后，线条笔直地穿过两个三角形。右：在 plane.obj 的 512 个小三角形上做朴素插值：折弯仍在，只是变小了（PlayStation 的变通办法）。朴素插值的最大误差：2 个三角形时 { $two } uv，512 个时 { $many } uv。
lesson3-number-naive-max-2 = 朴素插值最大误差（2 个三角形）
lesson3-uv-texels = { $uv } uv = { $texels } 纹素
lesson3-number-naive-max-512 = 朴素插值最大误差（512 个三角形）
lesson3-number-corrected-max = 校正后最大误差
lesson3-uv = { $uv } uv
lesson3-label-worst-ring = 圆环：最差的像素，{ $uv } uv = { $texels } 纹素
lesson3-label-delta-uv = |Δuv| (uv)
lesson3-figure-error_map-title = 朴素插值的 uv 错了多少
lesson3-figure-error_map-caption = 每个被覆盖像素上的 |uv_naive − uv_correct|，以 uv 为单位（见色条；1 uv = { $width }×{ $height } 纹理的 { $texels } 个纹素）。误差在四个角上为零（两种方式在那里都给出顶点值），沿对角线最大：这条边连接最近和最远的角（w = { $wmin } 和 { $wmax }，见图 1），而朴素权重在屏幕空间中沿它均匀变化。白色：三角形的边；圆环：最差的像素。{ $covered } 个被覆盖像素上平均 { $mean } uv = { $meantexels } 纹素。
lesson3-number-max-naive-correct = 最大 |朴素 − 校正|
lesson3-number-mean-naive = 朴素插值平均误差
lesson3-label-z-view-units = Z（观察空间单位）
lesson3-label-z-formula = Z = 1/(α/w0 + β/w1 + γ/w2)  (3.3)
lesson3-label-relative-1e7 = 相对误差 × 1e-7
lesson3-label-z-error = |Z − Z_exact| / Z_exact（光线–平面）
lesson3-label-error-percent = 误差 (%)
lesson3-label-naive-w-depth = 把 α·w0 + β·w1 + γ·w2 当深度：误差
lesson3-label-z-ndc = 屏幕权重插值的 z_ndc (3.4)
lesson3-figure-depth-title = 深度：观察深度 Z、朴素插值的 w 和 NDC z
lesson3-figure-depth-caption = 左上：每个像素的观察深度 Z (3.3)，从 { $zmin } 到 { $zmax } 个观察空间单位。右上：它与沿 −z 的光线–平面距离的相对差，最大 { $zerror }——浮点舍入。左下：用屏幕权重对 w 本身插值是错的，最多差 { $naive }%：w 在屏幕上不是仿射的，它的倒数才是。右下：用普通屏幕权重插值的 NDC z (3.4) 是精确的（误差 { $ndc }）：它已经除过 w，在屏幕上是仿射的。它随距离向 +1 聚集，这就是深度缓冲的精度在远处下降的原因。
lesson3-number-z-range = Z 的范围
lesson3-z-range-value = { $min } … { $max } 观察空间单位
lesson3-number-z-error = Z 的最大相对误差
lesson3-number-naive-w-error = 朴素插值 w 的最大相对误差
lesson3-number-z-ndc-error = 最大 |z_ndc − 精确值|
lesson3-label-naive-p-view = 朴素插值的 p_view 和法线 (3.1)
lesson3-label-delta-colour = |Δ 颜色| (1/255)
lesson3-label-shading-difference = 两种着色之差
lesson3-label-offset-px = 偏移（像素）
lesson3-label-naive-offset = 朴素插值的 p_view：偏离其像素的距离
lesson3-number-max-delta-colour = 最大 |Δ 颜色|
lesson3-of-255 = { $value } / 255
lesson3-number-mean-delta-colour = 平均 |Δ 颜色|
lesson3-number-max-delta-p-view = 最大 |Δp_view|
lesson3-view-units = { $value } 观察空间单位
lesson3-number-naive-off = 朴素插值的 p_view 偏离其像素（最大）
lesson3-px = { $value } 像素
lesson3-number-corrected-off = 校正后的 p_view 偏离其像素（最大）
lesson3-figure-model-title = 论坛上的问题，在模型上：着色位置该怎样插值？
lesson3-figure-model-caption = 着色器拿到的是观察空间位置（GAMES101 的 interpolated_shadingcoords）——它也必须做透视校正插值吗？上：用 Blinn-Phong 在朴素插值和校正后的 p_view 与法线处为 { $model } 着色。左下：两者之差，最大 { $max }、平均 { $mean }（满值 255）——看不出来，因为它的 { $triangles } 个三角形很小，角点的 w 几乎相同。右下：朴素插值的 p_view 投影回屏幕后，离它所着色的像素最远 { $naive } 像素（校正后为 { $corrected } 像素）：它不在该像素的光线上，所以不是那里看到的表面点。图 7 在两个大三角形上问同一个问题。
lesson3-figure-quad_shading-title = 同一个问题，在两个大三角形上：高光移动了
lesson3-figure-quad_shading-caption = 图 1 的四边形（虚线：它的两个三角形），不贴纹理，由紧贴其上方的点光源照明，用 Blinn-Phong 在朴素插值和校正后的 p_view 与法线处着色。角点的 w 相差很大时，朴素插值的着色点离透过像素看到的表面点很远（屏幕上最远 { $offset } 像素，见右下），所以光斑画错了位置并被拉长：最多相差 { $max }（满值 255）。论坛问题的答案：是的，p_view（和所有属性一样）要用 (3.2) 插值；在密集网格上误差小，在大三角形上误差大。
lesson3-label-axis-row = 沿第 y = { $y } 行的像素 x
lesson3-label-axis-column = 沿第 x = { $x } 列的像素 y
lesson3-label-naive-short = 朴素插值 (3.1)
lesson3-label-exact = 精确值（光线–平面）
lesson3-label-diagonal = 对角线
lesson3-label-red-row-column = 红色：第 y = { $y } 行，第 x = { $x } 列
lesson3-label-red-lines = 红色：这一行和这一列
lesson3-label-u-row = 沿这一行的 u
lesson3-label-u-column = 沿这一列的 u
lesson3-figure-scanlines-title = 沿一行和一列的 u：朴素插值、校正后与精确值
lesson3-figure-scanlines-caption = 左：穿过四边形的一行和一列像素（红色）；黄色圆环标出它们与对角线的交点。中、右：这条线上每个像素中心的 u。精确值（白点）来自把像素中心的光线经逆投影变换和逆视图变换投回去、与平面求交。朴素插值的 u (3.1) 在每个三角形内是直线，在对角线处折弯。沿这一行平面深度不变（相机没有滚转），所以精确的 u 在这里也是直线——朴素插值仍然是错的，因为它的权重来自其他深度的角点。沿这一列深度变化，精确的 u 是弯的；校正后的 u (3.2) 与它吻合。朴素插值在这一行上最多差 { $row } uv（{ $rowtexels } 纹素），在这一列上最多差 { $column } uv（{ $columntexels } 纹素）；校正后最多差 { $corrected } uv。
lesson3-number-naive-row = 这一行上朴素插值的最大误差
lesson3-number-naive-column = 这一列上朴素插值的最大误差
lesson3-number-corrected-both = 两条线上校正后的最大误差
lesson3-figure-why-title-short = 为什么除以 w 有效
lesson3-figure-why-empty = 在这个尺寸下这一列没有被覆盖的像素。
lesson3-label-chord = 过两端的直线
lesson3-label-naive-w = α·w0 + β·w1 + γ·w2（朴素插值）
lesson3-label-inv-z-units = 1/Z（1 / 观察空间单位）
lesson3-label-exact-u = 精确的 u（光线–平面）
lesson3-label-u-over-z-units = u/Z（1 / 观察空间单位）
lesson3-label-exact-u-over-z = 精确的 u/Z（光线–平面）
lesson3-label-z-curved = 沿这一列的 Z：弯的
lesson3-label-inv-z-straight = 沿这一列的 1/Z：直的
lesson3-label-u-curved = 沿这一列的 u：弯的
lesson3-label-u-over-z-straight = 沿这一列的 u/Z：直的
lesson3-figure-why-title = 为什么除以 w 有效：1/w 在屏幕上是仿射的
lesson3-figure-why-caption = 沿图 3 的那一列（深度在这里变化）。左：观察深度 Z 对屏幕 y 不是仿射的——它比过两端的直线低，最多低其范围的 { $z }——所以任何屏幕空间权重都不能对它插值；对角点的 w 做朴素插值（橙色）差得很远，并在对角线处折弯。右上：1/Z 落在它的直线上（误差 { $inv }）。下：u 偏离它的弦（{ $u }），而 u/Z 落在自己的弦上（{ $uoverz }）。这就是 (3.5)：用屏幕权重对 1/w 和 u/w 插值再相除，u = (u/w)/(1/w)，也就是 (3.2)；Z 是前者的倒数 (3.3)。
lesson3-number-bend-z = Z 的弯曲（占其范围的比例）
lesson3-number-bend-inv-z = 1/Z 的弯曲
lesson3-number-bend-u = u 的弯曲
lesson3-number-bend-u-over-z = u/Z 的弯曲

# 检查点（checks.rs）：各自检查什么、输入、期望值、提示
lesson3-check-one_over_w_from_the_plane_equation_equals_the_interpolated_one-about = (3.6) 在四边形的每个三角形上，(A·x_ndc + B·y_ndc + C)/D 在 4 个屏幕点处等于 α/w0 + β/w1 + γ/w2 (3.5)，相对容差 1e-6
lesson3-check-the_swapped_depth_formula_pairs_alpha_with_the_wrong_vertex-about = w = (1, 2, 4)，(α, β, γ) = (0.5, 0.3, 0.2)：Z = 1/0.7 = 1.428571 (3.3)；1/(α/w2 + β/w1 + γ/w0) = 1/0.475 = 2.105263；在 α = 1 处它给出 w2 = 4，而不是 w0 = 1
lesson3-check-perspective_correct_uv_matches_the_ray_plane_value-about = (3.2) 每个被覆盖像素的 uv 等于光线–平面交点的精确 uv，容差 1e-4
lesson3-check-naive_uv_is_off_on_the_grazing_plane-about = (3.1) 屏幕权重让掠射四边形上某处的 uv 偏差超过 0.2
lesson3-check-interpolated_depth_matches_the_exact_view_depth-about = (3.3) Z = 1/(α/w0+β/w1+γ/w2) 等于沿 −z 的光线–平面距离，相对容差 1e-4
lesson3-check-ndc_depth_with_screen_weights_is_exact-about = (3.4) 深度测试用的 z_ndc 等于交点的 NDC z，容差 1e-5
lesson3-check-both_modes_agree_under_an_orthographic_camera-about = 正交相机下每个 w 都是 1，所以 (3.1) = (3.2) = 精确的 uv
lesson3-check-corrected_weights_sum_to_one-about = 每个像素上所用的权重 (3.2) 之和为 1，容差 1e-5
lesson3-check-at_the_vertices_both_modes_give_the_vertex_values-about = 当 (α, β, γ) = (1, 0, 0) 等时，两种方式都返回该顶点自己的属性
lesson3-check-draw_interpolates_with_the_mode_it_is_given-about = draw 的 Naive 在每个像素上给出 (3.1)，PerspectiveCorrect 给出 (3.2)
lesson3-check-one_over_w_is_affine_on_screen_but_w_is_not-about = (3.5) 沿一列，精确的 1/Z 落在一条直线上（1e-9），而 Z 偏离它超过 5%
lesson3-check-corrected_view_position_lies_on_the_pixel_ray-about = 在圆环上，校正后的 p_view 投影回其像素中心（< 0.01 像素）
lesson3-check-input-1 = 掠射角下 6×6 的地面四边形（2 个三角形），{ $width }×{ $height }，全部 { $covered } 个被覆盖像素
lesson3-check-uv-hint-1 = uv 既不是 (3.2)，也不是已知的错误：检查 perspective_weights（varyings.rs），以及 prepare 是否保留了每个顶点的 inv_w = 1/w（src/raster/clip.rs）
lesson3-check-uv-hint-2 = 它等于朴素插值的值 (3.1)：w 被强制成了 1（课程的 toVector4() 陷阱：Vector4f(x, y, z, 1) 丢掉了 w），或者用的是屏幕权重
lesson3-check-uv-hint-3 = 它与权重 α/z_ndc 吻合：除以了 z_ndc 而不是 w（w 是裁剪空间的 w，即观察距离；NDC z 已经除过了）
lesson3-check-uv-hint-4 = 它只与 α·f0/w0 + β·f1/w1 + γ·f2/w2 吻合：忘了除以权重之和 α/w0 + β/w1 + γ/w2（即乘以 Z，(3.3)）
lesson3-check-uv-hint-5 = 它与权重 α·w 吻合：乘以了 w 而不是除以 w（把倒数 1/w 传进权重）
lesson3-check-uv-hint-6 = 在像素 ({ $v1 }, { $v2 }) 处，{ $hint }
lesson3-check-perspective-correct-uv-matches-the-ray-plane-value-1 = 最大 |uv − uv_exact| ≤ { $UV_TOL }
lesson3-check-perspective-correct-uv-matches-the-ray-plane-value-2 = 最大 { $drawn_max } uv，在像素 { $drawn_worst }
lesson3-check-naive-uv-is-off-on-the-grazing-plane-1 = Naive 方式与精确 uv 吻合，说明它在除以 w：检查 draw 对 Interpolation::Naive（朴素插值）是否使用屏幕权重 bary_screen（src/raster/draw.rs）
lesson3-check-naive-uv-is-off-on-the-grazing-plane-2 = 朴素插值的误差比预期小：相机是透视的吗？四边形还是两个大三角形吗？
lesson3-check-naive-uv-is-off-on-the-grazing-plane-3 = 最大 |uv_naive − uv_exact| > { $NAIVE_MARGIN }
lesson3-check-naive-uv-is-off-on-the-grazing-plane-4 = 最大 { $drawn_max } uv，在像素 { $drawn_worst }（平均 { $naive_mean }）
lesson3-check-interpolated-depth-matches-the-exact-view-depth-1 = Z 必须是 1/(α/w0 + β/w1 + γ/w2) (3.3)：检查 perspective_weights（varyings.rs）
lesson3-check-interpolated-depth-matches-the-exact-view-depth-2 = Z 是 1：每个 w 都被强制成了 1（课程的 toVector4() 陷阱：Vector4f(x, y, z, 1) 丢掉了 w）；保留除法中每个顶点的 1/w
lesson3-check-interpolated-depth-matches-the-exact-view-depth-3 = Z 等于 α·w0 + β·w1 + γ·w2：w 是用屏幕权重插值的；应对 1/w 插值再取倒数 (3.3)
lesson3-check-interpolated-depth-matches-the-exact-view-depth-4 = Z 与用 NDC z 算的 1/(α/z0 + β/z1 + γ/z2) 吻合：除以了 z_ndc 而不是 w (3.3)
lesson3-check-interpolated-depth-matches-the-exact-view-depth-5 = Z 等于 α/w0 + β/w1 + γ/w2：忘了取倒数，Z = 1/(α/w0 + β/w1 + γ/w2) (3.3)
lesson3-check-interpolated-depth-matches-the-exact-view-depth-6 = 最大 |Z − Z_exact| / Z_exact ≤ { $DEPTH_TOL }
lesson3-check-interpolated-depth-matches-the-exact-view-depth-7 = 最大 { $depth_max_rel }，在像素 { $depth_worst }
lesson3-check-ndc-depth-with-screen-weights-is-exact-1 = z_ndc 必须是用屏幕权重和顶点 NDC z 算出的 α·z0 + β·z1 + γ·z2 (3.4)：检查 draw_with（src/raster/draw.rs）
lesson3-check-ndc-depth-with-screen-weights-is-exact-2 = z_ndc 被做了透视校正：NDC z 已经除过 w，在屏幕上是仿射的，所以用普通的屏幕权重 (3.4)
lesson3-check-ndc-depth-with-screen-weights-is-exact-3 = 深度缓冲里存的是观察深度 Z，而不是 z_ndc (3.4)
lesson3-check-ndc-depth-with-screen-weights-is-exact-4 = 最大 |z_ndc − z_ndc_exact| ≤ 1e-5
lesson3-check-ndc-depth-with-screen-weights-is-exact-5 = 最大 { $z_ndc_max }，在像素 { $z_ndc_worst }
lesson3-check-both-modes-agree-under-an-orthographic-camera-1 = 正交相机下的四边形，{ $w }×{ $h }，全部 { $covered } 个被覆盖像素
lesson3-check-both-modes-agree-under-an-orthographic-camera-2 = 最大 |uv_naive − uv_correct| ≤ 1e-5，两者与精确 uv 的差都在 1e-4 以内
lesson3-check-both-modes-agree-under-an-orthographic-camera-3 = |朴素 − 校正| { $naive_vs_correct_max }，校正与精确值 { $drawn_max }，朴素与精确值 { $naive_max }
lesson3-check-both-modes-agree-under-an-orthographic-camera-4 = 每个 w = 1 时，(3.2) 就是 (3.1)：有差别说明校正后的权重没有按其和归一化，或者 w 不是裁剪空间的 w（是不是取自 z？）
lesson3-check-corrected-weights-sum-to-one-1 = 最大 |Σ 权重 − 1| ≤ 1e-5
lesson3-check-corrected-weights-sum-to-one-2 = 最大 { $weight_sum_max }
lesson3-check-corrected-weights-sum-to-one-3 = 权重 Z·(α/w0, β/w1, γ/w2) 只有除以它们的和之后才和为 1：忘了除以 α/w0 + β/w1 + γ/w2 (3.2)
lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-1 = { $mode }，在顶点 { $i }
lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-2 = 四边形的两个三角形，(α, β, γ) = (1, 0, 0)、(0, 1, 0)、(0, 0, 1)，两种方式
lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-3 = uv 和 p_view 等于顶点的值，容差 1e-5
lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-4 = 最大差 { $v1 }（{ $v2 }）
lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-5 = 在顶点处，校正后的权重是 (1/w0, 0, 0)·w0 = (1, 0, 0)：得到别的值说明权重没有除以它们的和，或者 1/w 属于另一个顶点（inv_w 的顺序）
lesson3-check-draw-interpolates-with-the-mode-it-is-given-1 = 用每种方式绘制的掠射四边形；片元的 Fragment::varyings 对比 Fragment::interpolate(mode)
lesson3-check-draw-interpolates-with-the-mode-it-is-given-2 = 相等，容差 1e-6
lesson3-check-draw-interpolates-with-the-mode-it-is-given-3 = 最大差 { $v1 }（方式 { $v2 }）
lesson3-check-draw-interpolates-with-the-mode-it-is-given-4 = draw 在 draw_with（src/raster/draw.rs）中按方式选择权重：Naive 和 PerspectiveCorrect 是否弄反了，或者总是用同一种方式？
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-1 = 第 x = { $x } 列
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-2 = 被覆盖的像素
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-3 = 少于 3 个
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-4 = 四边形在这一列覆盖的像素太少：相机还是本课的相机吗？
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-5 = 第 x = { $x } 列 { $v1 } 个被覆盖像素中心处的精确观察深度
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-6 = 1/Z 偏离过两端的直线 ≤ 其范围的 1e-9，Z 偏离它 > 0.05
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-7 = 1/Z { $inv }，Z { $z }
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-8 = 光线–平面的值来自 clip_from_view 的逆：投影变换矩阵的 w 行是 (0, 0, −1, 0) 吗？这样才有 w = −z_view（transform.rs，(1.4)）
lesson3-check-corrected-view-position-lies-on-the-pixel-ray-1 = 一个模型
lesson3-check-corrected-view-position-lies-on-the-pixel-ray-2 = 找不到 tutor 的资源文件：设置 TUTOR_ASSETS，或在源码目录中运行
lesson3-check-corrected-view-position-lies-on-the-pixel-ray-3 = 校正后的 p_view 就是朴素插值的值：w 被强制成了 1（课程的 toVector4() 陷阱），或者用的是屏幕权重 (3.1)
lesson3-check-corrected-view-position-lies-on-the-pixel-ray-4 = p_view 必须用校正后的权重插值 (3.2)：着色点偏离像素的光线，说明它的权重不是 Z·(α/w0, β/w1, γ/w2)，例如没有除以它们的和
lesson3-check-corrected-view-position-lies-on-the-pixel-ray-5 = { $w }×{ $h } 的 assets/torus.obj，{ $v3 } 个被覆盖像素：p_view 用 clip_from_view 和视口变换投影
lesson3-check-corrected-view-position-lies-on-the-pixel-ray-6 = 校正后的 p_view 离其像素中心在 0.01 像素以内
lesson3-check-corrected-view-position-lies-on-the-pixel-ray-7 = 校正后 { $correct } 像素，朴素插值 { $naive } 像素
lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-1 = ({ $x }, { $y })：{ $from_plane } 对比 { $interpolated }
lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-2 = 掠射四边形的两个三角形，在权重为 (⅓, ⅓, ⅓)、(0.7, 0.2, 0.1)、(0.1, 0.1, 0.8)、(0.25, 0.6, 0.15) 的屏幕点处
lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-3 = 由过裁剪空间角点的平面 A·x + B·y + C·w = D 得到的 1/w，即 (A·x_ndc + B·y_ndc + C)/D，等于 α/w0 + β/w1 + γ/w2，相对容差 1e-6
lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-4 = 最大相对差 { $worst }；{ $v2 }
lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-5 = (3.6) 平面方程除以 w：A·x/w + B·y/w + C = D/w；x/w 和 y/w 是 NDC 坐标，所以 1/w 在屏幕上是仿射的
lesson3-check-the-swapped-depth-formula-pairs-alpha-with-the-wrong-vertex-1 = 顶点 0、1、2 处 w = (1, 2, 4)；(α, β, γ) = (0.5, 0.3, 0.2)，以及顶点 0 本身 (1, 0, 0)
lesson3-check-the-swapped-depth-formula-pairs-alpha-with-the-wrong-vertex-2 = (3.3)：1/(0.5/1 + 0.3/2 + 0.2/4) = 1/0.7 = 1.428571，顶点 0 处为 1；调换后：1/(0.5/4 + 0.3/2 + 0.2/1) = 1/0.475 = 2.105263，顶点 0 处为 4
lesson3-check-the-swapped-depth-formula-pairs-alpha-with-the-wrong-vertex-3 = (3.3) { $z }，顶点 0 处 { $z_vertex }；调换后 { $v3 }，顶点 0 处 { $swapped_vertex }
lesson3-check-the-swapped-depth-formula-pairs-alpha-with-the-wrong-vertex-4 = α 属于顶点 0，所以它除以 w0：Z = 1/(α/w0 + β/w1 + γ/w2)；调换后的写法只在 w0 = w2 时才一致

# 练习（practice.rs）
lesson3-practice-task-perspective_weights = (3.2) 由屏幕权重 (α, β, γ) 和三个顶点的裁剪空间 w 求透视校正插值的权重：(α/w0, β/w1, γ/w2) 除以它们的和
lesson3-practice-start = 每个权重是屏幕权重除以其顶点的 w：q = (α/w0, β/w1, γ/w2)。它们与正确的权重成比例，但和不为 1；把 q 除以 q.x + q.y + q.z（这个和是 1/Z，(3.3)）。Vec3 按分量相除：`bary_screen / w`。
lesson3-practice-picture-caption = 本课的掠射棋盘格四边形，其 uv 用 perspective_weights 插值。
lesson3-practice-weights_match_hand_computed_values-about = (3.2) α, β, γ = (0.2, 0.3, 0.5) 且 w = (1, 2, 4) 时给出 (0.421053, 0.315789, 0.263158)
lesson3-practice-weights_sum_to_one-about = (3.3) 对任意 w，权重之和为 1，容差 1e-5
lesson3-practice-equal_w_leaves_the_screen_weights-about = w0 = w1 = w2 时没有透视：权重就是 α, β, γ
lesson3-practice-grazing_quad_uv_matches_the_ray_plane_value-about = 在本课四边形的每个像素上，用你的权重得到的 uv 等于精确的光线–平面 uv，容差 1e-4
lesson3-practice-suspects-1 = 这是屏幕权重 (3.1)：w 被强制成了 1——课程框架的 toVector4() 陷阱 Vector4f(x, y, z, 1.0) 丢掉了真正的 w——或者根本没用 w；把每个权重除以其顶点的 w
lesson3-practice-suspects-2 = α/w0, β/w1, γ/w2 只差一个因子：把它们除以其和 α/w0 + β/w1 + γ/w2（即乘以 Z，(3.3)），使和为 1
lesson3-practice-suspects-3 = 乘以了 w 而不是除以 w：权重是 α/w0, β/w1, γ/w2（1/w 在屏幕上是仿射的，w 不是，(3.5)）
lesson3-practice-suspects-4 = 乘以了 w 而不是除以 w，而且没有归一化：用 α/wi，再除以它们的和
lesson3-practice-suspects-5 = 除了两次 w：屏幕权重已经经过一次除以 w（投影变换）；再除一次 w，不是两次
lesson3-practice-suspects-6 = 除以了各个 w 之和：要除的是商之和 α/w0 + β/w1 + γ/w2（它是 1/Z，(3.3)）
lesson3-practice-suspects-7 = Z 被线性插值成了 α·w0 + β·w1 + γ·w2：在屏幕上仿射的是 1/w 而不是 w，所以 Z = 1/(α/w0 + β/w1 + γ/w2) (3.3)，(3.5)
lesson3-practice-hint-1 = 权重既不是 (3.2) 也不是已知的错误：这里 q = bary_screen / w = { $q }，其和为 { $sum }，q 除以这个和是 { $normalized }
lesson3-practice-compare-with-1 = perspective_weights(bary_screen = { $v1 }, w = { $v2 })
lesson3-practice-weights-sum-to-one-1 = 和为 1 ± 1e-5 的权重：{ $expected }
lesson3-practice-weights-sum-to-one-2 = { $actual }（和 { $sum }）
lesson3-practice-grazing-quad-uv-matches-the-ray-plane-value-1 = 最大 |uv − uv_exact| { $err }，在像素 ({ $x }, { $y })：uv ({ $x2 }, { $y2 }) 对比 ({ $x3 }, { $y3 })
lesson3-practice-grazing-quad-uv-matches-the-ray-plane-value-2 = 在该像素 (α, β, γ) = { $v1 }，w = { $v2 }：{ $v3 }
lesson3-practice-grazing-quad-uv-matches-the-ray-plane-value-3 = { $width }×{ $height } 的本课掠射四边形，{ $covered } 个被覆盖像素，uv = 顶点 uv 的加权和
lesson3-practice-grazing-quad-uv-matches-the-ray-plane-value-4 = 最大 |uv − uv_exact| ≤ 1e-4
