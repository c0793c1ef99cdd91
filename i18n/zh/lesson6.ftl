lesson6-title = 用 TBN 矩阵做凹凸贴图（切线空间）
lesson6-formula-6_1-meaning = 高度是最近纹素颜色向量的长度，与课程的读法相同：黑色为 0，白色为 255·√3 ≈ 441.7。
lesson6-formula-6_2-meaning = 沿 u 和沿 v 再走一个纹素时高度升高多少（W × H：高度图以纹素计的尺寸；h 是高度），再乘以 kh·kn = 0.2·0.1 = 0.02。
lesson6-formula-6_3-meaning = 在切线空间中，凹凸后的法线背离上坡的一侧倾斜；以 t、b、n 为列的 TBN 把它变到观察空间。
lesson6-formula-6_4-meaning = 课程只由法线构造的标架：它对 uv 的布局一无所知，依赖于相机，并在 x = z = 0 处除以零（tutor 在那里改用 t = +x）。
lesson6-formula-6_5-meaning = 课程的 t 只在 y = 0 处是切向量；它以观察空间纬度的两倍（最多 45°）倾出表面，在 45° 处它落在 n 上，b = 0，凹凸随之消失。把它中间分量的符号改成负号就能修正。
lesson6-formula-6_6-meaning = t 和 b 是 u 和 v 在表面上增大的方向（∂p/∂u、∂p/∂v），由三角形的边 e1、e2 及其 uv 差求得；每个顶点把它所在各三角形的结果相加。
lesson6-formula-6_7-meaning = 对顶点法线做 Gram-Schmidt 正交化；符号让镜像的 uv 保持镜像。顶点的 t 用模型-视图变换矩阵变到观察空间，经过插值，并在每个像素上重复这一步。
lesson6-summary = 凹凸贴图让光滑的表面看起来粗糙，却不移动它：高度图 h(u, v) 说明表面会升高多少，它沿 u 和 v 的差分说明表面会朝哪边倾斜，着色前法线就朝那边偏转。偏转写在切线标架中——t 沿 u，b 沿 v，n 指出表面——矩阵 TBN = [t b n] 把它变到观察空间（切线空间 → 观察空间）。课程只由法线构造 t，这是一条捷径：它忽略 uv 的布局，因此凹凸的方向与纹理错开，在赤道以外它甚至不垂直于 n，并且在 x = z = 0 处除以零。本课先严格按课程的步骤做（kh = 0.2，kn = 0.1，h = |RGB|，取 0–255 的尺度），再由每个三角形的 uv 导数正确地构造标架，把两者并排展示。
lesson6-step-1 = 像第 1–3 课那样光栅化模型：在每个像素上得到观察空间位置 p、法线 n、uv，以及（用于 uv 标架的）顶点切向量 (t, w)，全部透视校正插值。
lesson6-step-2 = (6.1) 读取 uv 处、右边一个纹素（u + 1/W）处和上面一个纹素（v + 1/H）处的高度，W × H 是高度图的尺寸。
lesson6-step-3 = (6.2) dU 和 dV：升高量乘以 kh·kn。
lesson6-step-4 = 构造切线标架：课程的标架只由 n 得到 (6.4)；或者由 uv 布局得到——逐三角形求出 (6.6)，在每个顶点相加，正交归一化 (6.7)，用模型-视图变换矩阵变到观察空间，插值后在每个像素上再次正交归一化。
lesson6-step-5 = (6.3) n' = normalize(TBN·(−dU, −dV, 1))，TBN 以 t、b、n 为列。
lesson6-step-6 = 用 n' 代替 n 着色（Blinn-Phong，第 4 课）。表面并不移动：轮廓保持光滑（移动表面是第 7 课）。
lesson6-look-1 = 高度图：平坦区域（砖面、灰缝）给出 dU = dV = 0，n 保持不变；只有它们之间的斜坡才使法线偏转。
lesson6-look-2 = 法线：凹凸后的图只在高度图有斜坡的地方与光滑的图不同；uv 标架把竖直的灰缝边缘（h 沿 u 变化）向左右倾斜，课程的标架却把它向上下倾斜——转了大约 90°。
lesson6-look-3 = 标架：课程的 t（红）沿观察空间的经线，并向 n 倾出表面；uv 标架的 t 沿 u 增大的方向，顺着砖的行。
lesson6-look-4 = 观察空间纬度 ±45° 处的带（|n_y| = 0.707）：那里课程的 t = ±n 且 b = 0，所以凹凸在它的图中消失——在夹角图的中间一栏是亮的，在放大图中被框出。
lesson6-look-5 = x = z = 0（观察空间中 n = ±y）：在透视中看到的球面上，它位于轮廓的顶端和底端或刚好在其背后；青色标记显示课程在哪里几乎除以零。

# mod.rs
lesson6-mod-run-1 = 第 6 课（凹凸贴图）
lesson6-mod-run-2 = 无法读取 --texture 给出的纹理
lesson6-mod-run-3 = { $v1 }（{ $v2 } 个三角形，{ $v4 }×{ $v5 } 下 { $v3 } 个可见像素）
lesson6-mod-run-4 = 高度图
lesson6-mod-run-5 = { $width }×{ $height } 纹素，h = |RGB| 从 { $v3 } 到 { $v4 }（0–255 尺度）
lesson6-mod-run-6 = kh, kn, kh·kn
lesson6-mod-run-7 = 来自 --texture 给出的纹理
lesson6-mod-run-8 = 课程的顶点颜色 (148, 121, 92)/255
lesson6-mod-run-9 = uv 退化的三角形（没有切向量）
lesson6-mod-run-10 = 探测像素（x，y 向上）
lesson6-mod-run-11 = ({ $px }, { $py })，uv ({ $u }, { $v })，h = { $h }
lesson6-mod-run-12 = 探测点的 dU, dV
lesson6-mod-run-13 = 探测点的 n（插值）
lesson6-mod-run-14 = 探测点的课程 t, b
lesson6-mod-run-15 = 探测点的 uv 标架 t, b
lesson6-mod-run-16 = 探测点的 n'（课程，uv 标架）
lesson6-mod-run-17 = 探测点的 angle(n' 课程, n' uv)
lesson6-mod-run-18 = { $name } t = { $v2 } b = { $v3 } n = { $v4 }
lesson6-mod-run-19 = 探测像素 ({ $px }, { $py })：两个标架与凹凸后的法线
lesson6-mod-run-20 = uv 标架
lesson6-mod-run-21 = 课程：t·n = { $v1 }（6.5：2y·√(x²+z²) = { $v2 }），倾出表面 { $v3 }°，|b| = { $v4 }
lesson6-mod-run-22 = ln = (−dU, −dV, 1) = ({ $v1 }, { $v2 }, 1)
lesson6-mod-run-23 = n' = normalize(TBN·ln)：课程 { $v1 }   uv 标架 { $v2 }
lesson6-mod-run-24 = 没有朝向相机的可见像素
lesson6-mod-run-25 = angle(t 课程, t uv) 平均 / 最大
lesson6-mod-run-26 = 课程的 t 倾出表面 平均 / 最大
lesson6-mod-run-27 = angle(n' 课程, n' uv) 平均 / 最大
lesson6-mod-run-28 = x = z = 0 附近的像素（√(x²+z²) < 0.1）
lesson6-label-model = 模型
lesson6-label-probe = 探测点
lesson6-label-course = 课程
# scene.rs
lesson6-scene-name-1 = 课程的标架 (6.4)
lesson6-scene-name-2 = uv 导数标架 (6.6, 6.7)
# figures.rs
lesson6-figures-height-map-figure-1 = h = |RGB|
lesson6-figures-height-map-figure-2 = (6.1) h(u, v)，0–255 尺度
lesson6-figures-height-map-figure-3 = (6.2) dU：右边一个纹素的 h − h
lesson6-figures-height-map-figure-4 = (6.2) dV：上面一个纹素的 h − h
lesson6-figures-height-map-figure-5 = 高度图（{ $width }×{ $height } 纹素，以 { $dw }×{ $dh } 显示，最近纹素；u 向右，v 向上）。左：h(u, v) = |RGB|，取 0–255 尺度，与课程的读法相同。中和右：(6.2) 的差分 dU 和 dV，即 kh·kn = { $v5 } 乘以再走一个纹素处的高度减去此处的高度；高度图平坦处为零，斜坡上很大。红色圆环是探测像素的 uv。
lesson6-label-size = 尺寸
lesson6-figures-height-map-figure-6 = { $width }×{ $height } 纹素
lesson6-figures-height-map-figure-7 = h 的范围
lesson6-figures-height-map-figure-8 = kh, kn, kh·kn
lesson6-figures-height-map-figure-9 = |dU|, |dV| 最大值
lesson6-figures-height-map-figure-10 = 高度图及其差分
lesson6-figures-differences-figure-1 = dU = { $v1 }·({ $h_u } − { $h0 }) = { $v4 }
lesson6-figures-differences-figure-2 = dV = { $v1 }·({ $h_v } − { $h0 }) = { $v4 }
lesson6-figures-differences-figure-3 = 一个方格 = 一个纹素；u →，v ↑
lesson6-figures-differences-figure-4 = 探测点 uv ({ $x }, { $y }) 周围的纹素，每个画成一个方格（高度图 { $width }×{ $height }）。(6.2) 走一个纹素：u + 1/W 是右边的下一个纹素（红），v + 1/H 是上面的下一个（绿；v 向上增大，图像的行向下），W × H 是高度图的尺寸。高度写到三位小数，所以它们之差乘以 0.02 就是写在下面的 dU 和 dV。若步长取 1 而不是 1/W，u 会被钳制到高度图的边缘，读到很远的一个纹素。
lesson6-figures-differences-figure-5 = (u, v) 所在的纹素
lesson6-figures-differences-figure-6 = 第 { $i } 列，第 { $j } 行
lesson6-figures-differences-figure-7 = dU, dV
lesson6-figures-differences-figure-8 = dU 和 dV 从哪里来
lesson6-figures-normals-figure-1 = n，未扰动
lesson6-figures-normals-figure-2 = 课程标架中的 n'
lesson6-figures-normals-figure-3 = uv 标架中的 n'
lesson6-figures-normals-figure-4 = 颜色 = (n + 1)/2，观察空间：
lesson6-figures-normals-figure-5 = 红 x →，绿 y ↑，蓝 z 指向眼睛
lesson6-figures-normals-figure-6 = 白色圆环：探测点
lesson6-figures-normals-figure-7 = 观察空间法线显示为颜色 (n + 1)/2：红 = x（右），绿 = y（上），蓝 = z（朝向眼睛）。左：插值得到的法线，光滑。中和右：(6.3) n' = normalize(TBN·(−dU, −dV, 1))，同样的 dU、dV 放在两个标架中。高度图平坦处 n' = n（砖面带一点噪声）；在斜坡上 n' 倾斜。在课程的标架中，倾斜的方向与纹理错开（见标架图），并在其 t = ±n 的带上消失。白色圆环：探测点。
lesson6-figures-normals-figure-8 = 可见像素
lesson6-figures-normals-figure-9 = n' 与 n 相差超过 5° 的像素（uv 标架）
lesson6-figures-normals-figure-10 = 未扰动与凹凸后的法线
lesson6-figures-shading-figure-1 = 用 n 的 Blinn-Phong
lesson6-figures-shading-figure-2 = 用 n'，课程的标架
lesson6-figures-shading-figure-3 = 用 n'，uv 标架
lesson6-figures-shading-figure-4 = kd 来自 --texture 给出的纹理
lesson6-figures-shading-figure-5 = kd = 课程的 (148, 121, 92)/255
lesson6-figures-shading-figure-6 = Blinn-Phong（第 4 课），使用课程的材质、位于课程所给位置的两个光源和课程的眼睛 (0, 0, 10)，都像课程框架那样当作观察空间的数值，与第 4 课和第 7 课的着色完全相同；{ $kd }。各栏之间只有法线不同——表面并不移动（那是第 7 课）——所以轮廓保持光滑。比较砖的边缘如何受光：在 uv 标架中，朝左上的边缘被上方的光源照亮；课程的标架把每个倾斜转了大约 90°，并在其塌缩带上丢失了倾斜。
lesson6-figures-shading-figure-7 = 光源（观察空间）
lesson6-figures-shading-figure-8 = { $v1 } 和 { $v2 }，I = { $v3 }
lesson6-figures-shading-figure-9 = ka, ks, p
lesson6-figures-shading-figure-10 = 普通着色与凹凸着色
# frames.rs
lesson6-frames-frames-figure-1 = t 红，b 绿，n 蓝
lesson6-frames-frames-figure-2 = 观察空间向量的投影
lesson6-frames-frames-figure-3 = (6.4) 课程的标架，只由 n 得到
lesson6-frames-frames-figure-4 = (6.6, 6.7) 由 uv 得到的标架
lesson6-frames-frames-figure-5 = 每隔 { $spacing } 个像素画一个切线标架（探测点处画得更大并带圆环）。每个箭头是观察空间中一个长度在其深度处约为 { $len } 像素的向量，从该点画到“点 + 向量”经投影变换后的位置，所以指向眼睛的向量看起来很短。左：课程的 t（红）沿观察空间的经线，并以纬度的两倍向 n 倾出表面 (6.5)；在 45° 处它落在 n 上，b（绿）缩成零。右：t 沿 u 增大的方向，b 沿 v 增大的方向，两者都在表面内，n 垂直于表面——所以 dU 让法线沿纹理的 u 方向偏转。
lesson6-frames-frames-figure-6 = 标架间距
lesson6-frames-frames-figure-7 = { $spacing } 像素
lesson6-frames-frames-figure-8 = 箭头长度
lesson6-frames-frames-figure-9 = ≈ { $len } 像素
lesson6-frames-frames-figure-10 = 两种切线标架
lesson6-frames-angle-figure-1 = 此处 x = z = 0：√(x²+z²) = { $v1 }
lesson6-frames-angle-figure-2 = 最接近 x = z = 0：√(x²+z²) = { $v1 }
lesson6-frames-angle-figure-3 = angle(t 课程, t uv)
lesson6-frames-angle-figure-4 = (6.5) |课程的 t 倾出表面|
lesson6-frames-angle-figure-5 = angle(n' 课程, n' uv)
lesson6-frames-angle-figure-6 = 左：每个像素上课程的 t 与 uv 标架的 t 之间的夹角，0–180°。在默认的球面上它几乎处处约为 90°：课程的 t 位于 n 与观察空间 y 轴所在的平面内，而 uv 的 t 沿纹理的行，所以课程把 dU 用在了本该用 dV 的地方。（那里一条淡淡的曲线是 uv 接缝，u = 0 与 u = 1 在此相接，两侧各自累加自己三角形的切向量；在球的极点，uv 的 t 绕极点旋转。）中：课程的 t 的 |asin(t·n)|，即它离开切平面多远 (6.5)：只有观察空间法线水平（y = 0）处为 0，|y| = 1/√2 处为 90°（亮带：那里 t = ±n，b = 0，dU 和 dV 都丢失了）。右：两个凹凸后的法线之间的夹角：高度图平坦处为零，斜坡上很大。青色：与 x = z = 0 相差约 6° 以内的法线（√(x²+z²) < 0.1），课程在那里除以 ≈ 0；在透视中看到的球面上，这个方向位于轮廓的最顶端和最底端或刚好在其背后。
lesson6-frames-angle-figure-7 = angle(t 课程, t uv) 平均 / 最大
lesson6-frames-angle-figure-8 = 课程的 t 倾出表面，平均 / 最大
lesson6-frames-angle-figure-9 = 课程标架塌缩的像素（|倾角| > 80°）
lesson6-frames-angle-figure-10 = angle(n' 课程, n' uv) 平均 / 最大
lesson6-frames-angle-figure-11 = √(x²+z²) < 0.1 的像素
lesson6-frames-angle-figure-12 = 最小的 √(x²+z²)
lesson6-frames-angle-figure-13 = { $v1 }，在像素 { $v2 }
lesson6-frames-angle-figure-14 = 两个标架在哪里不同
lesson6-frames-collapse-zoom-figure-1 = n'，课程的标架：t ≈ +n 的带
lesson6-frames-collapse-zoom-figure-2 = n'，uv 标架：同样的像素
lesson6-frames-collapse-zoom-figure-3 = 法线图中的像素 { $x0 }–{ $x1 } × { $y0 }–{ $y1 }（屏幕坐标，y 向上），每个显示为 { $zoom }×{ $zoom } 的方块。白色轮廓是课程的 t 倾出表面超过 80° 的带 (6.5)。在带内 TBN·ln ≈ (1 − dU)·n − dV·b，而 b ≈ 0：倾斜丢失了，所以灰缝的边缘变淡（或者在 dU > 1 处法线翻转）；uv 标架（右）保留了它们。
lesson6-frames-collapse-zoom-figure-4 = 带内的像素（倾角 > +80°）
lesson6-frames-collapse-zoom-figure-5 = 课程的标架在哪里塌缩
lesson6-label-degrees = 度
# checks.rs
lesson6-checks-height_is_the_length_of_rgb_on_the_0_255_scale-about = (6.1) h = |RGB|，各通道取 0–255：白色为 255·√3 ≈ 441.7
lesson6-checks-flat_height_map_leaves_the_normal_unchanged-about = (6.2)、(6.3) 常数高度图上 dU = dV = 0，所以在两种标架中都有 n' = n
lesson6-checks-known_slope_gives_a_known_normal-about = (6.2)、(6.3) 每个纹素升高 2 个灰度级的线性斜坡给出 dU = 0.02·2√3，以及手算的 n'
lesson6-checks-tbn_maps_ln_with_columns_not_rows-about = (6.3) TBN·ln = −dU·t − dV·b + n，转置的矩阵会算错
lesson6-checks-tbn_columns_are_orthogonal_and_n_has_unit_length-about = (6.6)、(6.7) uv 标架是正交归一的；(6.4) 课程的 b = n × t
lesson6-checks-course_t_is_not_perpendicular_to_n_off_the_equator-about = (6.5) 课程的 t 满足 t·n = 2y·√(x²+z²)：只有在 y = 0 处它才是切向量
lesson6-checks-no_nan_where_x_and_z_are_zero-about = (6.4) 在 n = ±y 处，课程的标架和凹凸后的法线保持有限
lesson6-checks-uv_tangent_points_where_u_grows-about = (6.6) 在 plane.obj 上（u 沿 +x，v 沿 −z），每个顶点都有 t = +x、b = −z
lesson6-checks-tangent_goes_to_view_space_with_the_model_view_matrix-about = 在非均匀缩放下，M·t 仍垂直于法线的 M⁻ᵀ·n
lesson6-checks-bumped_normals_are_finite_unit_vectors_on_the_sphere-about = (6.3) 渲染出的球面上每个凹凸后的法线，在两种标架中长度都为 1
lesson6-checks-height-is-the-length-of-rgb-on-the-0-255-scale-1 = h 是纹素 (R, G, B) 在 0–255 尺度上的长度：√(R²+G²+B²)。0.577·441.7 = 255 说明取了平均值；接近 1.7 的值说明用了 0–1 尺度（少乘了 255）
lesson6-checks-height-is-the-length-of-rgb-on-the-0-255-scale-2 = 纹素 (255, 255, 255)
lesson6-checks-height-is-the-length-of-rgb-on-the-0-255-scale-3 = 纹素 (200, 100, 50)
lesson6-checks-flat-height-map-leaves-the-normal-unchanged-1 = uv { $uv }，{ $v2 }：dU = { $d_u }，dV = { $d_v }，n' = { $v5 }
lesson6-checks-flat-height-map-leaves-the-normal-unchanged-2 = 16×16、灰度 128 的高度图，n = { $v1 }，包括边缘在内的四个 uv，两种标架
lesson6-checks-flat-height-map-leaves-the-normal-unchanged-3 = dU = dV = 0 且 n' = n
lesson6-checks-flat-height-map-leaves-the-normal-unchanged-4 = 最大的 |n' − n| 或 |dU|、|dV| = { $v1 }（{ $v2 }）
lesson6-checks-flat-height-map-leaves-the-normal-unchanged-5 = dU 和 dV 必须减去 h(u, v)，因此在平坦的高度图上为零；这时 TBN·(0, 0, 1) 是 TBN 的第三列，它必须就是 n 本身（而不是 t 或 b）
lesson6-checks-known-slope-gives-a-known-normal-1 = dU = kh·kn·(h(u + 1/W, v) − h(u, v)) = 0.02·2√3 = { $step }；若步长取 1 而不是 1/W，h(u + 1, v) 被钳制到最后一列，得到 dU = { $wrong_step }。ln = (−dU, −dV, 1)：法线背离上坡的一侧倾斜，所以在 t = +x、b = +y 时它是 (−{ $step2 }, 0, 1) 归一化后的结果（不归一化的话 n'.z 保持为 1）
lesson6-checks-known-slope-gives-a-known-normal-2 = u 斜坡：第 10 个纹素处的 dU
lesson6-checks-known-slope-gives-a-known-normal-3 = u 斜坡：dV（各行相同）
lesson6-checks-known-slope-gives-a-known-normal-4 = v 斜坡：第 43 行处的 dV（v 向上增大）
lesson6-checks-known-slope-gives-a-known-normal-5 = v 从下往上增大，所以 h(u, v + 1/H) 是往上一行（行号 − 1）的纹素；dV 为负说明行是自上而下读的
lesson6-checks-known-slope-gives-a-known-normal-6 = v 斜坡：dU（各列相同）
lesson6-checks-known-slope-gives-a-known-normal-7 = u 斜坡：n'.x，n' = { $v1 }
lesson6-checks-known-slope-gives-a-known-normal-8 = u 斜坡：n'.z，n' = { $v1 }
lesson6-checks-known-slope-gives-a-known-normal-9 = v 斜坡：n'.y，n' = { $v1 }
lesson6-checks-tbn-maps-ln-with-columns-not-rows-1 = t = { $v1 }，b = { $v2 }，n = { $v3 }，dU = { $d_u }，dV = { $d_v }
lesson6-checks-tbn-maps-ln-with-columns-not-rows-2 = TBN 按行而不是按列填写（转置了）：TBN = Mat3::from_cols(t, b, n)，所以 TBN·ln = −dU·t − dV·b + n = { $v1 }；按行的版本给出 { $v2 }
lesson6-checks-tbn-maps-ln-with-columns-not-rows-3 = 一个按行与按列结果不同的情形
lesson6-checks-tbn-maps-ln-with-columns-not-rows-4 = 按列 { $v1 }，按行 { $v2 }
lesson6-checks-tbn-maps-ln-with-columns-not-rows-5 = 这个情形必须能区分两者
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-1 = 一个 uv 面积为 0.98 的三角形
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-2 = 一个切向量和一个副切向量
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-3 = triangle_tangents（三角形的切向量）拒绝了一个有效的 uv 布局：行列式是 Δu1·Δv2 − Δu2·Δv1
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-4 = 三角形 { $p }，uv { $uv }，顶点法线 { $v3 }
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-5 = n = { $v1 } 处课程的标架
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-6 = Gram-Schmidt：t' = normalize(t − (n·t)·n)，然后 b' = ±n × t'；直接用 (6.6) 的原始 t 和 b，在 uv 有剪切的地方它们是歪斜的
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-7 = 忘了归一化：t' 和 n 必须是单位向量，这样 b' = n × t' 也是
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-8 = t' 与原始 t 同向，n' = n
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-9 = 让 t 对 n 正交化，而不是让 n 对 t：法线不能动
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-10 = 课程的 b = n × t（按这个顺序）；t × n 指向相反的方向
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-11 = b = n × t 同时垂直于 n 和 t
lesson6-checks-course-t-is-not-perpendicular-to-n-off-the-equator-1 = 课程的 t = (x·y/s, s, z·y/s)，s = √(x²+z²)，与作业中写的一样：它是单位向量，t·n = 2y·s，所以只有在 y = 0 处它才是切向量，在 y = 1/√2 处它等于 n（把它中间分量的符号改成负号就会使 t·n = 0）
lesson6-checks-course-t-is-not-perpendicular-to-n-off-the-equator-2 = 对单位向量 n，课程的 t 长度为 1；先把 n 归一化
lesson6-checks-no-nan-where-x-and-z-are-zero-1 = 标架是有限的，但 n' 不是单位向量：忘了把 TBN·ln 归一化
lesson6-checks-no-nan-where-x-and-z-are-zero-2 = 极点处出现 NaN：那里 √(x²+z²) = 0，x·y/0 是 NaN；要防护这个除法（tutor 的 course_tbn 在 x = z = 0 处使用 t = +x）
lesson6-checks-no-nan-where-x-and-z-are-zero-3 = n = { $n }，dU = 0.3，dV = −0.2
lesson6-checks-no-nan-where-x-and-z-are-zero-4 = 有限的标架和单位长度的 n'
lesson6-checks-no-nan-where-x-and-z-are-zero-5 = 球面模型能加载
lesson6-checks-no-nan-where-x-and-z-are-zero-6 = tutor 的资源文件必须就位
lesson6-checks-no-nan-where-x-and-z-are-zero-7 = assets/sphere.obj：全部 1223 个顶点处的 uv 标架，包括极点
lesson6-checks-no-nan-where-x-and-z-are-zero-8 = 有限的单位切向量
lesson6-checks-no-nan-where-x-and-z-are-zero-9 = { $bad } 个有问题；在北极的第一个顶点 t = { $v2 }，w = { $w }
lesson6-checks-no-nan-where-x-and-z-are-zero-10 = 切线之和为零或与 n 平行的顶点需要一个后备方向（任一单位向量 ⊥ n），而不是 normalize(0) = NaN
lesson6-checks-uv-tangent-points-where-u-grows-1 = 平面模型能加载
lesson6-checks-uv-tangent-points-where-u-grows-2 = tutor 的资源文件必须就位
lesson6-checks-uv-tangent-points-where-u-grows-3 = t 必须是 ∂p/∂u：t = (Δv2·e1 − Δv1·e2)/det，b = (Δu1·e2 − Δu2·e1)/det，其中 det = Δu1·Δv2 − Δu2·Δv1；交换两条边的 uv 差，或丢掉 det 的符号，都会使标架旋转或翻转
lesson6-checks-uv-tangent-points-where-u-grows-4 = plane.obj，289 个顶点：所有顶点上 t·(+x) 的最小值
lesson6-checks-uv-tangent-points-where-u-grows-5 = plane.obj：所有顶点上 b·(−z) 的最小值，b = w·(n × t)
lesson6-checks-uv-tangent-points-where-u-grows-6 = 手性 w 必须让 w·(n × t) 指向 v 增大的方向：在平面上 n × t = y × x = −z，所以 w = +1
lesson6-checks-tangent-goes-to-view-space-with-the-model-view-matrix-1 = model-view = scale(3, 1, 1)，t = { $v1 }，n = { $v2 }
lesson6-checks-tangent-goes-to-view-space-with-the-model-view-matrix-2 = 切向量是两点之差，所以它用 M 本身变换；若用法线的逆转置矩阵，它会是 { $v1 }，t·n = { $v2 }
lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-1 = sphere.obj 和 bricks_height.png 能加载
lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-2 = tutor 的资源文件必须就位
lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-3 = 本课的球面配 bricks_height.png，96×96：{ $count } 个凹凸后的法线
lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-4 = 全部有限，且 |n'| = 1 ± 1e-5
lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-5 = 最大的 ||n'| − 1| = { $v1 }（n' = { $v2 }）
lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-6 = 忘了归一化：在正交归一的标架中 TBN·ln 的长度是 √(dU² + dV² + 1)，在课程的标架中可以是任意值
# practice.rs
lesson6-practice-task-tbn = (6.4) 课程由单位法线 n = (x, y, z) 构造的标架：t = (x·y/√(x²+z²), √(x²+z²), z·y/√(x²+z²))，b = n × t，TBN 以 t、b、n 为列——并且在 x = z = 0 处 t = (1, 0, 0)
lesson6-practice-task-perturbed_normal = (6.3) n' = normalize(TBN · ln)，其中 ln = (−dU, −dV, 1)
lesson6-practice-start = tbn：let s = (x·x + z·z).sqrt()；若 s 为 0（极点）则用 t = Vec3::X，否则 t = (x·y/s, s, z·y/s)；b = n.cross(t)；Mat3::from_cols(t, b, n)——按列，所以 TBN·(1, 0, 0) = t。perturbed_normal（凹凸后的法线）：(tbn * Vec3::new(-d_u, -d_v, 1.0)).normalize()。
lesson6-practice-picture-caption = 本课的模型配本课的高度图：你在每个像素上算出的凹凸后法线 n'，显示为颜色 (n' + 1)/2。
lesson6-practice-tbn_has_t_b_n_as_its_columns-about = (6.4) 对 n = normalize(0.3, 0.5, 0.8) 和 normalize(−0.6, −0.3, 0.2)，TBN·x = t，TBN·y = n × t，TBN·z = n
lesson6-practice-tbn_has_no_nan_where_x_and_z_are_zero-about = (6.4) 在 n = (0, ±1, 0) 处，√(x² + z²) = 0，标架是有限的，第三列为 n
lesson6-practice-flat_heights_leave_the_normal_unchanged-about = (6.3) dU = dV = 0 给出 n' = n
lesson6-practice-known_slope_gives_a_known_normal-about = (6.3) 在标架 [x y z] 中，dU = 0.5、dV = −0.25 给出 normalize(−0.5, 0.25, 1)；在倾斜的课程标架中也一样
lesson6-practice-tbn-hint-1 = TBN 按行而不是按列填写：Mat3::from_cols(t, b, n) 把 t、b、n 放在列上，使 TBN·ln = ln.x·t + ln.y·b + ln.z·n；from_cols_array_2d 接收的也是列
lesson6-practice-tbn-hint-2 = b = t × n 指错了方向：课程用的是 b = n × t (6.4)；叉积不满足交换律
lesson6-practice-tbn-hint-3 = b 被归一化了：课程的标架直接使用 b = n × t（t 不垂直于 n，所以 |b| < 1）
lesson6-practice-tbn-hint-4 = 列的顺序错了：TBN = [t b n]，法线在最后，所以 ln = (0, 0, 1) 映射到 n
lesson6-practice-tbn-hint-5 = t 和 b 对调了：t 在前——dU（u 方向的斜率）与 t 相配
lesson6-practice-tbn-hint-6 = 由 (6.4) 算出 t，b = n × t，返回 Mat3::from_cols(t, b, n)：这里 t = { $v1 }，b = { $v2 }
lesson6-practice-compare-tbn-1 = tbn(n = { $v1 })
lesson6-practice-tbn-has-no-nan-where-x-and-z-are-zero-1 = tbn(n = { $v1 })
lesson6-practice-tbn-has-no-nan-where-x-and-z-are-zero-2 = 有限，第三列为 n
lesson6-practice-tbn-has-no-nan-where-x-and-z-are-zero-3 = 极点处出现 NaN：那里 √(x² + z²) = 0，而 t 要除以它——它为 0 时用 t = (1, 0, 0)（任意单位向量都行；课程的代码在这里得到 NaN）
lesson6-practice-normal-hint-1 = ln = (−dU, −dV, 1)，带负号：法线背离上坡方向倾斜 (6.3)
lesson6-practice-normal-hint-2 = 没有归一化：在斜坡上 TBN·ln 比 1 长；着色需要 normalize(TBN·ln)
lesson6-practice-normal-hint-3 = dU 和 dV 对调了：dU 与 t（第一列）相配，dV 与 b 相配
lesson6-practice-normal-hint-4 = 乘的是 TBN 的转置（ln·TBN，或把标架按行放）：应当是 TBN·ln = −dU·t − dV·b + n
lesson6-practice-normal-hint-5 = ln 没有变到标架中：n' = normalize(TBN·ln)，ln 在切线空间中
lesson6-practice-normal-hint-6 = 斜率又乘了一次 kh·kn：dU 和 dV 传进来时已经含有 kh·kn (6.2)；直接使用它们
lesson6-practice-normal-hint-7 = n' = normalize(TBN · (−dU, −dV, 1)) (6.3)：这里 TBN·ln = { $v1 }
lesson6-practice-compare-normal-1 = perturbed_normal({ $what }, dU = { $d_u }, dV = { $d_v })（凹凸后的法线）
lesson6-practice-flat-heights-leave-the-normal-unchanged-1 = n = { $v1 } 处的课程标架
lesson6-practice-known-slope-gives-a-known-normal-1 = 标架 [x y z]
lesson6-practice-known-slope-gives-a-known-normal-2 = n = { $v1 } 处的课程标架
lesson6-practice-picture-1 = 第 6 课的凹凸贴图
