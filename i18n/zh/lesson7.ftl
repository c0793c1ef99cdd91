lesson7-title = 位移贴图
lesson7-in-one-line = 位移贴图按高度图 h(u, v) 把表面沿其法线移动。
lesson7-formula-7_1-meaning = 着色器把着色点沿插值得到的、未扰动的法线 n 移动 kn 乘以高度。
lesson7-formula-7_2-meaning = 移动后的点用凹凸法线照亮；只有 l、v 和 r² 看得到这次移动，像素看不到。
lesson7-formula-7_3-meaning = 真正的位移：每个顶点沿自己的法线移动 kn 乘以其 uv 处的高度；之后光栅化器看到的是新形状。
lesson7-formula-7_4-meaning = 中点细分：每条边一个新顶点，由它两侧的三角形共用，每个三角形分成四个。
lesson7-formula-7_5-meaning = tutor 的高度尺度：灰色纹素的值，乘以模型半径 R 的 8 %。课程的原始尺度会把点移动多达 44 个单位。
lesson7-formula-7_6-meaning = 凹凸的斜率取“升高 / 水平距离”：高度的一步除以表面上一个纹素的长度（课程的 kh = 0.2 变成 W/|∂p/∂u|），这样 n' 就是位移后表面的法线。
lesson7-summary = 位移贴图按高度图 h(u, v) 把表面沿其法线移动。凹凸贴图（第 6 课）只偏转法线。GAMES101 的位移着色器更进一步：它把着色点沿未扰动的法线 n 移动，p' = p + kn·n·h(u, v) (7.1)，再用凹凸法线照亮 p' (7.2)。但它运行在片元着色器中，此时光栅化器已经决定了三角形覆盖哪些像素、深度是多少：移动后的点只影响光照中的 l、v 和 r²。覆盖、深度以及轮廓都与光滑网格完全相同——球仍是一个完美的圆盘。要改变形状，几何本身必须移动：细分网格，直到高度图有细节的地方都有顶点，且每条边的中点由其两侧的两个三角形共用，这样不会裂开 (7.4)；然后把每个顶点沿自己的法线移动 kn·h(uv) (7.3)。这时灰缝在轮廓上切出凹口，砖块从轮廓上凸出。尺度：课程把 h 读作 0–255 尺度上的 |RGB|（最大 441），kn = 0.1，所以它的着色点最多移动 44 个观察空间单位，是相机距离的四倍——作为光照技巧无害，但会把网格撕裂。tutor 读 h = |RGB|/√3 ∈ [0, 1]，kn = 0.08·R，R 是模型的半径 (7.5)：移动最多为尺寸的 8 %，且凹凸斜率与位移后的表面一致 (7.6)。
lesson7-step-1 = 在片元的 uv 处读取高度 h(u, v) (7.5)，以及右边一个纹素和上边一个纹素处的高度。
lesson7-step-2 = 凹凸法线：n' = normalize(TBN·(−dU, −dV, 1))，斜率 dU、dV 见 (7.6)（第 6 课的 (6.3)）。
lesson7-step-3 = 着色器中的位移：把着色点沿未扰动的法线移动，p' = p + kn·n·h (7.1)，再用 n' 照亮 p' (7.2)。覆盖和深度在着色器运行之前就已确定。
lesson7-step-4 = 真正的位移：细分 L 次 (7.4)。每条边只得到一个中点，由两侧的三角形共用；每个三角形变成四个。V' = V + E，T' = 4T。形状此时还不变：中点位于平的三角形上。
lesson7-step-5 = 把每个顶点沿自己的法线移动：v' = v + kn·h(uv)·n (7.3)。uv 接缝处同一顶点的各个副本按它们的平均位移移动，所以网格保持闭合。
lesson7-step-6 = 由移动后的面重新计算法线，照常渲染：覆盖、深度和轮廓现在都随高度变化。
lesson7-look-1 = 图 1：凹凸与着色器位移看起来几乎一样。差异图大多是舍入噪声（255 中的 0 或 1）；最大的差异在明亮的斜面上，那里陡峭的高光 max(0, n·h)^150 对移动后的 p 有反应。轮廓逐像素完全相同。
lesson7-look-2 = 图 2：用课程的 0–255 高度时，着色点移动几十个单位；光的 1/r² 衰减和高光变化很大。轮廓仍然不动。
lesson7-look-3 = 图 3：只有真正位移的网格才有凹凸不平的轮廓：灰缝处有凹口，砖块凸出。它的着色来自移动后的面本身。
lesson7-look-4 = 图 4：真正的位移获得（绿）和失去（品红）的覆盖；青色是原来的轮廓，黄色是位移后的轮廓。高度 ≥ 0，所以表面只会变大。
lesson7-look-5 = 图 5：轮廓处的特写：资源文件的三角形、细分后的三角形（同样平的形状），以及越过原轮廓的移动后的顶点。
lesson7-look-6 = 图 6：中点规则：一条边上的两个三角形共用它的中点，所以分割之后（以及任何移动之后）它们仍然相接。
lesson7-mod-run-1 = 第 7 课（位移贴图）
lesson7-figures-shader-figure-1 = 凹凸：n' 在 p 处
lesson7-figures-shader-figure-2 = 位移着色器：n' 在 p' 处 (7.1)
lesson7-figures-shader-figure-3 = |凹凸 − 位移|
lesson7-figures-shader-figure-4 = 覆盖像素上的平均 |凹凸 − 位移|（0–255）
lesson7-figures-shader-figure-5 = 最大 |凹凸 − 位移|（0–255）
lesson7-figures-shader-figure-6 = 颜色改变的像素
lesson7-figures-shader-figure-7 = 覆盖改变的像素
lesson7-figures-level-table-4 = （载入时）
lesson7-figures-run-1 = kn = { $AMPLITUDE }·R = { $AMPLITUDE }·{ $r_shown } = { $kn_model_shown } 模型单位 = { $kn_model_shown }·{ $view_scale } = { $v7 } 观察空间单位（每个模型单位 { $view_scale } 个观察空间单位：模型矩阵（模型变换）的缩放）
lesson7-figures-run-2 = 凹凸与着色器中的位移对比，tutor 的尺度：轮廓相同，光照略有不同
lesson7-figures-run-3 = { $name }，{ $v2 }×{ $v3 }。左：在插值得到的点 p 处用凹凸法线计算 Blinn-Phong。中：同样的法线在 p' = p + kn·n·h (7.1) (7.2) 处，kn = { $v4 } 个观察空间单位（半径的 8 %，见关键数值），所以点最多移动 kn·h_max = { $shown }·{ $max } = { $shown2 }，h_max 是所绘像素读到的最大高度。右：8 位颜色的差，平均 { $mean }，最大 { $max2 }/255：是舍入噪声，以及斜面上的高光，那里移动后的 p 对 l、v 和 r² 的改变最大。光源大约在 40 个单位之外，{ $v10 } 的移动几乎不改变光照。轮廓逐像素完全相同：光栅化器在着色器运行之前就已决定了覆盖。
lesson7-figures-run-4 = kn（观察空间单位）
lesson7-figures-run-5 = 着色点的最大移动（观察空间单位）
lesson7-figures-run-6 = 用课程的常数再做一次：h 取 0–255，kn = 0.1——移动巨大，轮廓依旧相同
lesson7-figures-run-7 = 作业中的 GAMES101 位移着色器：h = 最近纹素在 0–255 尺度上的 |RGB|（最大 441），kn = 0.1，kh = 0.2，课程的切线标架 (6.4)。着色点最多移动 kn·h_max = 0.1·{ $h } = { $v2 } 个观察空间单位（h_max 是所绘像素读到的最大 |RGB|）——而相机只在 10 之外。高的点（默认高度图的砖面，h ≈ 350）跳过了相机和光源的深度，从背后被照亮而变暗；低的点（灰缝，h ≈ 70）还保留一些光。覆盖仍有 { $coverage_changed } 个像素改变：在着色器中移动 p 不会移动任何像素。
lesson7-figures-run-8 = 着色点的最大移动（观察空间单位）
lesson7-figures-run-9 = 细分 ×{ $levels }，未移动
lesson7-figures-run-10 = 位移着色器 (7.1)
lesson7-figures-run-11 = 真正的位移 (7.3)
lesson7-figures-run-12 = 真正的位移：细分后的网格移动了顶点——这时轮廓改变了
lesson7-figures-run-13 = 左：{ $name } 按中点规则 (7.4) 细分 { $levels } 次，{ $triangles } → { $triangles2 } 个三角形，尚未移动：看起来和原来一样，因为中点位于平的三角形上（覆盖与原来相差 { $changed } 个像素）。中：图 1 中只在着色器里的位移。右：每个顶点沿其法线移动 kn·h(uv) (7.3)，kn = { $v6 } 个模型单位，法线由移动后的面重新计算：轮廓随高度变化——在默认的砖块上，灰缝切出凹口，砖块凸出。
lesson7-figures-run-14 = 细分层数
lesson7-figures-run-15 = 之前的顶点 / 三角形
lesson7-figures-run-16 = 之后的顶点 / 三角形
lesson7-figures-run-17 = 顶点的最大移动（模型单位）
lesson7-figures-run-18 = 覆盖的像素：原始 → 位移后
lesson7-figures-run-19 = 绿：获得 { $gained } px   品红：失去 { $lost } px
lesson7-figures-run-20 = 灰：两者都覆盖（{ $v1 } px），位移后的渲染调暗
lesson7-figures-run-21 = 青：原轮廓   黄：位移后的轮廓
lesson7-figures-run-22 = 橙色虚线：右边放大 ×{ $zoom } 的区域
lesson7-figures-run-23 = 两个轮廓：原始覆盖与真正位移后的覆盖
lesson7-figures-run-24 = 来自两次渲染的 id 缓冲。灰：两者都覆盖（位移后的渲染，调暗）。绿：真正的位移获得的像素，{ $gained }；品红：它失去的像素，{ $lost }。青色是原始覆盖的轮廓（位移着色器完全保持它），黄色是位移后网格的轮廓。右：虚线框，×{ $zoom }。覆盖的像素：原来 { $covered }，+ 获得 { $gained } − 失去 { $lost } = 之后 { $after }。这里的高度都 ≥ 0，所以表面只会变大；黄线在 h 低的地方（默认砖块的灰缝）凹进去。
lesson7-figures-run-25 = 获得的像素
lesson7-figures-run-26 = 失去的像素
lesson7-figures-run-27 = 覆盖的像素，原始
lesson7-figures-run-28 = 覆盖的像素，位移后
lesson7-figures-run-29 = 覆盖：两者、获得、失去
lesson7-figures-run-30 = 特写 ×{ $zoom }
lesson7-figures-run-31 = 资源文件的三角形（第 0 层）
lesson7-figures-run-32 = 细分，第 { $levels } 层
lesson7-figures-run-33 = 顶点已移动 (7.3)
lesson7-figures-run-34 = 资源文件的三角形，点：它们的顶点
lesson7-figures-run-35 = 细分后的三角形
lesson7-figures-run-36 = 原轮廓
lesson7-figures-run-37 = 轮廓处的特写：细分和位移前后的三角形
lesson7-figures-run-38 = 轮廓右边缘处一个 { $side }×{ $side } 像素的框，×{ $zoom_w }，画出赢得像素的三角形的边。左：资源文件本身的三角形（黄色，带顶点）——太粗，承载不了高度图。中：{ $levels } 层之后，数量为 { $v5 }×（白色），位于同样的黄色三角形之内：形状同样是平的。右：同样的顶点沿其法线移动 (7.3)；青线是原轮廓，移动后的表面现在越过了它。
lesson7-figures-run-39 = 每个原三角形对应的三角形数
lesson7-figures-run-40 = 框（屏幕像素）
lesson7-figures-run-41 = { $name }：{ $vertices } 个顶点，{ $triangles } 个三角形
lesson7-figures-run-42 = 高度图
lesson7-figures-run-43 = 半径 R（模型单位）
lesson7-figures-run-44 = 课程的顶点颜色 (148, 121, 92)/255——它的位移着色器不读颜色纹理，所以不使用 --texture
lesson7-figures-run-45 = kn，tutor 的尺度 (7.5)
lesson7-figures-run-46 = 细分层数
lesson7-figures-run-47 = 顶点 之前 → 之后
lesson7-figures-run-48 = 三角形 之前 → 之后
lesson7-figures-run-49 = 细分后与另一个顶点位置重复的顶点（uv 接缝的副本，一起移动）
lesson7-figures-run-50 = 开放的边（接缝已焊接），位移 之前 → 之后
lesson7-figures-run-51 = 顶点的最大位移（模型单位）
lesson7-figures-run-52 = { $v1 }（R 的 { $v2 } %）
lesson7-figures-run-53 = 着色点的最大移动，tutor / 课程（观察空间单位）
lesson7-figures-run-54 = 轮廓像素 获得 / 失去
lesson7-figures-run-55 = { $gained } / { $lost }
lesson7-figures-run-56 = 位移着色器改变的覆盖
lesson7-figures-run-57 = { $coverage_changed } px（tutor），{ $coverage_changed2 } px（课程）
lesson7-figures-run-58 = 平均 |凹凸 − 位移|，tutor / 课程（0–255）
lesson7-figures-run-59 = 细分层级 (7.4)：V' = V + E，E' = 2E + 3T（每条边一分为二，每个三角形增加三条内部边），T' = 4T
lesson7-drawing-midpoint-figure-1 = a b c 和 b d c 共用边 bc：两者只有一个中点 m_bc
lesson7-drawing-midpoint-figure-2 = E' = 2E + 3T = 2·5 + 3·{ $v1 } = { $edges }：{ $shared_by_two } 条在内部，由两个三角形共用；{ $open } 条在边界上
lesson7-drawing-midpoint-figure-3 = 两个三角形 abc、bdc
lesson7-drawing-midpoint-figure-4 = 每条边中点处的新顶点
lesson7-drawing-midpoint-figure-5 = m_bc，两者共用
lesson7-drawing-midpoint-figure-6 = abc 的四个子三角形
lesson7-drawing-midpoint-figure-7 = bdc 的四个子三角形
lesson7-drawing-midpoint-figure-8 = 1–3 各保留一个角，4 是中间那个
lesson7-drawing-midpoint-figure-9 = 中点规则 (7.4)：每条边一个新顶点，每个三角形变四个三角形
lesson7-drawing-midpoint-figure-10 = 两个三角形（黄色的边）共用边 bc，经过一层中点细分。每条边在中点得到一个新顶点（红色）；bc 两侧的三角形使用同一个 m_bc（带圈），所以它们的新边相接，无论现在还是顶点移动之后都不会裂开。子三角形 1–3 各保留一个角，子三角形 4 是中间那个；全部保持原来的绕序。
lesson7-drawing-midpoint-figure-11 = 顶点 之前 → 之后
lesson7-drawing-midpoint-figure-12 = 三角形 之前 → 之后
lesson7-drawing-midpoint-figure-13 = 两个三角形的边数
lesson7-drawing-midpoint-figure-14 = 之后的边数：E' = 2E + 3T
lesson7-checks-zero_height_map_changes_nothing-about = h ≡ 0：位移着色器的图像等于凹凸的图像，真正的位移不移动任何顶点
lesson7-checks-shading_point_moves_along_n_by_kn_times_h-about = (7.1) 在两种高度尺度上 p' − p = kn·h·n (7.5)
lesson7-checks-displacement_uses_the_unperturbed_normal-about = (7.1) 即使凹凸法线 n' 倾斜，p 仍沿 n 移动
lesson7-checks-displaced_vertices_move_by_exactly_kn_h_along_their_normals-about = (7.3) 细分后的圆环的每个顶点都满足 v' − v = kn·h(uv)·n
lesson7-checks-subdivision_keeps_the_mesh_watertight-about = (7.4) 每条边由两个三角形共用，V' = V + E，T' = 4T
lesson7-checks-midpoints_have_unit_normals_and_averaged_uvs-about = (7.4) n_m = normalize(n_a + n_b)，uv_m 和 m 取平均
lesson7-checks-subdivision_alone_keeps_the_silhouette-about = (7.4) 中点位于平的三角形上：覆盖不变
lesson7-checks-shader_keeps_the_silhouette_but_true_displacement_changes_it-about = (7.1) 不移动任何像素；(7.3) 让轮廓按预期的量变大
lesson7-checks-seam_copies_move_together_so_no_crack_opens-about = uv 接缝的副本按同一个向量移动；分开移动就会裂开
lesson7-checks-course_constants_reproduce_the_games101_displacement_shader-about = 本课的课程尺度着色器等于 src/games101.rs 中的着色器
lesson7-checks-bump_normal_matches_the_truly_displaced_surface-about = (7.6) 凹凸的斜率等于位移后表面的斜率
lesson7-checks-asset-1 = 资源文件能载入
lesson7-checks-asset-2 = 运行 `cargo run --release --bin make-assets`
lesson7-checks-bricks-1 = 资源文件能载入
lesson7-checks-bricks-2 = 运行 `cargo run --release --bin make-assets`
lesson7-checks-zero-height-map-changes-nothing-1 = 球体资源文件带有 uv
lesson7-checks-zero-height-map-changes-nothing-2 = sphere.obj，全黑的高度图（h = 0），kn = 0.2，64×64；第 1 层的真正位移
lesson7-checks-zero-height-map-changes-nothing-3 = 最大颜色差 0，着色点最大移动 0，顶点最大移动 0
lesson7-checks-zero-height-map-changes-nothing-4 = 颜色 { $colour }，着色点 { $shader_move }，顶点 { $moved }
lesson7-checks-zero-height-map-changes-nothing-5 = h = 0 时什么都不能移动：找一个不随 h 消失的偏移——高度被居中为 h − 0.5、kn 被加上而不是乘上，或者点只移动了 kn·n
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-1 = { $what } { $v2 }
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-2 = { $what } { $v2 }（误差 { $error }）
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-3 = 在尺度要求 0–1 的地方把 h 当作原始的 0–255 值 (7.5)
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-4 = h 差了 √3 倍：tutor 的 h 是 |RGB|/√3，课程的是 0–255 上的 |RGB| (7.5)
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-5 = 着色点没有移动：被照亮的必须是点 p' = p + kn·n·h (7.1)
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-6 = 在 { $what } 尺度上 p' − p 是 kn·h·n 的 { $ratio } 倍：p' = p + kn·n·h(u, v) (7.1)，h 在片元的 uv 处读取
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-7 = 灰色纹素 128，n = (1, 2, 2)/3；tutor：h = |RGB|/√3 = 0.502，kn = 0.2；课程：h = 0–255 上的 |RGB| = 221.7，kn = 0.1
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-8 = p' − p = kn·h·n，|p' − p|：{ $v1 }（相对误差 ≤ 1e-4）
lesson7-checks-displacement-uses-the-unperturbed-normal-1 = 沿扰动后的法线而不是未扰动的法线位移：(7.1) 把 p 沿插值得到的 n 移动；凹凸法线 n' 只用于光照 (7.2)
lesson7-checks-displacement-uses-the-unperturbed-normal-2 = p' − p 必须沿插值得到的、未扰动的法线 n (7.1)
lesson7-checks-displacement-uses-the-unperturbed-normal-3 = 斜坡高度图（h = u），n = (0, 0.6, 0.8)，kn = 0.2
lesson7-checks-displacement-uses-the-unperturbed-normal-4 = p' − p 与 n 相差 0.01° 以内，而 n' 与 n 倾斜超过 5°
lesson7-checks-displacement-uses-the-unperturbed-normal-5 = p' − p 与 n 相差 { $off_n }°，与 n' 相差 { $off_bumped }°；n' 倾斜 { $tilt }°
lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-1 = 圆环资源文件带有 uv
lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-2 = 顶点移动了，但不是沿它的法线（沿位置向量，还是用了重新计算的法线？）：v' = v + kn·h(uv)·n，用顶点自己的 n (7.3)
lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-3 = 在尺度要求 0–1 的地方把 h 当作原始的 0–255 值：任何顶点的移动都不能超过 kn (7.5)
lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-4 = 沿 n 移动的量不对：kn·h(uv)，h 取 tutor 的 0–1 尺度，在顶点的 uv 处读取 (7.3) (7.5)
lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-5 = torus.obj 细分一次（{ $v1 } 个顶点），砖块高度图，kn = 0.05，接缝分开
lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-6 = 每个顶点 |v' − v − kn·h(uv)·n| ≤ 1e-6，且没有移动超过 kn（h ≤ 1）
lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-7 = 最大误差 { $max_err }，与 n 的最大夹角 { $max_angle }°，最大移动 { $max_move }
lesson7-checks-subdivision-keeps-the-mesh-watertight-1 = 八面体，第 { $level } 层
lesson7-checks-subdivision-keeps-the-mesh-watertight-2 = V' = V + E = { $v1 }，T' = 4T = { $v2 }，每条边由两个三角形共用，V − E + T = 2
lesson7-checks-subdivision-keeps-the-mesh-watertight-3 = V' = { $v2 }，T' = { $t2 }，{ $e2 } 条边中 { $open } 条开放、{ $over_shared } 条被过多共用，V − E + T = { $euler }
lesson7-checks-subdivision-keeps-the-mesh-watertight-4 = 中点按三角形而不是按边生成：一条边上的两个三角形必须共用同一个新顶点，否则这条边一分为二，裂缝就出现了
lesson7-checks-subdivision-keeps-the-mesh-watertight-5 = 八面体第 1–3 层；sphere.obj（uv 接缝按位置焊接）第 1 层
lesson7-checks-subdivision-keeps-the-mesh-watertight-6 = 每一层都有 V' = V + E，每条边恰好由两个三角形共用
lesson7-checks-subdivision-keeps-the-mesh-watertight-7 = 八面体 V { $v1 }；球 V { $v2 } + E { $e } = { $v4 }，{ $edges } 条焊接后的边中 { $shared_by_two } 条由两个三角形共用
lesson7-checks-subdivision-keeps-the-mesh-watertight-8 = 在球上，接缝副本位置相同但 uv 不同：不漏的分割让接缝边得到重合的中点
lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-1 = 法线取了平均却没有重新归一化：|(n_a + n_b)/2| = cos(θ/2) < 1，这会让每个中点处的漫反射项变暗 (7.4)
lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-2 = 中点的 uv 和位置是边两端的平均值 (7.4)
lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-3 = sphere.obj 细分一次：{ $v1 } 个中点
lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-4 = |n_m| = 1，n_m = normalize(n_a + n_b)，uv_m 和 m 取平均（误差 < 1e-5）
lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-5 = 最小 |n_m| { $min_len }，误差：法线 { $n_err }，uv { $uv_err }，位置 { $p_err }
lesson7-checks-subdivision-alone-keeps-the-silhouette-1 = sphere.obj，96×96（覆盖 { $v1 } 个像素），原样载入和细分两次
lesson7-checks-subdivision-alone-keeps-the-silhouette-2 = 覆盖最多相差 2 个像素（轮廓处的舍入）
lesson7-checks-subdivision-alone-keeps-the-silhouette-3 = 获得 { $gained }，失去 { $lost }
lesson7-checks-subdivision-alone-keeps-the-silhouette-4 = 中点被推到外面（归一化到球面上，或沿法线移动）：单纯的细分必须让每个中点留在它平的边上；移动是 (7.3) 的事
lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-1 = 球体资源文件带有 uv
lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-2 = 位移着色器改变了哪个三角形赢得某个像素：p' 只能影响光照 (7.2)；覆盖和深度来自顶点
lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-3 = 真正的位移让轮廓变大得太少：顶点移动了吗 (7.3)，移动量是 kn·h 且 h ∈ [0, 1] 吗？
lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-4 = 真正的位移让轮廓移得太远（或向内）：应沿朝外的法线移动 kn·h(uv)，h 取 0–1 尺度 (7.5)
lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-5 = sphere.obj 配砖块高度图，kn = 0.08，96×96（覆盖 { $area } 个像素）
lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-6 = 着色器：0 个像素换了归属；真正的位移（第 2 层）：获得 { $low } 到 { $high } 个像素，失去 ≤ 2 个
lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-7 = 着色器：{ $ids_differ } 个像素换了归属；真正的位移：获得 { $gained }，失去 { $lost }
lesson7-checks-seam-copies-move-together-so-no-crack-opens-1 = 球体资源文件带有 uv
lesson7-checks-seam-copies-move-together-so-no-crack-opens-2 = sphere.obj 细分一次，高度 h = u（接缝一侧为 0，另一侧为 1），kn = 0.1
lesson7-checks-seam-copies-move-together-so-no-crack-opens-3 = 分开：裂缝约为 kn = { $kn }；共用：不比之前宽（{ $before }），每条焊接的边由两个三角形共用
lesson7-checks-seam-copies-move-together-so-no-crack-opens-4 = 分开：裂缝 { $split }；共用：{ $shared }，{ $v3 } 条开放的边
lesson7-checks-seam-copies-move-together-so-no-crack-opens-5 = 接缝顶点的每个副本各自采样自己的 uv 并单独移动：给同一位置的副本同一个移动量（它们的平均值），否则表面会沿接缝撕开
lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-1 = 一帧图像
lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-2 = 见 src/games101.rs
lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-3 = sphere.obj 配砖块高度图，96×96：本课的课程尺度着色器与 games101::render(displacement)
lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-4 = 没有像素相差超过 1/255，赢得像素的三角形相同
lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-5 = { $differ } 个像素不同，{ $ids } 个像素被另一个三角形赢得
lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-6 = 课程尺度与 src/games101.rs 不再一致：h = 最近纹素的 |RGB|·255，dU = kh·kn·Δh，标架 course_tbn(n)，p' = p + kn·n·h
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-1 = 平面资源文件带有 uv
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-2 = uv 导数
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-3 = 退化的 uv
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-4 = plane.obj 的 uv
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-5 = plane.obj（宽 2 个单位，u 沿 +x），高度 h = u，kn = 0.1：其中心处的凹凸法线与真正位移后平面的法线比较
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-6 = 彼此相差 0.2° 以内
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-7 = 相差 { $angle }°；位移后的表面倾斜 { $v2 }°，凹凸法线 { $v3 }°
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-8 = 凹凸斜率是“升高 / 水平距离”(7.6)：kn·Δh 除以表面上一个纹素的长度 |∂p/∂u|/W——而不是课程固定的 kh = 0.2（或者真正的位移没有把平面的顶点沿 n 移动 kn·h）
lesson7-practice-task-displaced_point = (7.1) 按高度移动的着色点：p' = p + kn·n·h(u, v)，沿表面法线 n（n_bumped 用来照亮该点，而不是它移动的方向）
lesson7-practice-start = 一行：p + kn * h * n。函数同时拿到两条法线，因为着色器手边两条都有；点沿插值得到的表面法线 n 移动，然后用 n_bumped 照亮。
lesson7-practice-picture-caption = 本课的模型和高度图，配课程的位移着色器：在你位移后的点上用凹凸后的法线计算 Blinn-Phong。
lesson7-practice-zero_height_leaves_the_point_where_it_is-about = (7.1) h = 0 时恰好 p' = p，kn = 0.1 和 kn = 0.35 都是
lesson7-practice-point_moves_along_n_by_kn_times_h-about = (7.1) p = (1, 2, 3)，n = normalize(1, 1, 0)：kn = 0.1、h = 2.5 给出 p' = p + 0.25·n，kn = 0.4、h = 1.5 给出 p + 0.6·n，无论 n_bumped 是什么
lesson7-practice-move_is_kn_h_long_at_the_course_scale-about = (7.1) 高度像课程中一样最大到 441 时，在五个点上沿 n 的 |p' − p| = kn·h，分别用课程的 kn = 0.1 以及 kn = 0.02 和 0.25
lesson7-practice-hint-1 = 位移用了扰动后的法线：应沿表面法线 n（插值得到、未扰动）移动 p——n_bumped 只用来照亮移动后的点 (7.1)
lesson7-practice-hint-2 = 缺少 kn：p' = p + kn·n·h；没有它，点会跳 h 个单位（课程的高度最大到 441）
lesson7-practice-hint-3 = 缺少 h：p' = p + kn·n·h(u, v)，移动量与高度成正比
lesson7-practice-hint-4 = 逆着 n 移动了：高度为正时 p' = p + kn·n·h 朝外
lesson7-practice-hint-5 = 返回的是偏移量，不是移动后的点：p' = p + kn·n·h
lesson7-practice-hint-6 = kh 不属于这里：kh·kn 缩放的是凹凸斜率 (6.2)；位移是 kn·h (7.1)
lesson7-practice-hint-7 = kn 被固定为 0.1（课程的值）：应使用传入的 kn，p' = p + kn·n·h
lesson7-practice-hint-8 = kh 占了 kn 的位置：kh = 0.2 缩放的是凹凸的高度差 (6.2)；点移动 kn·h (7.1)
lesson7-practice-hint-9 = 高度被除以了 255：h 按课程的读法使用，即纹素颜色在 0 … 255 单位下的范数（最大 441）
lesson7-practice-hint-10 = p' = p + kn·n·h(u, v)，沿未扰动的 n (7.1)：这里 kn·h = { $v1 }，移动 kn·h·n = { $v2 }
lesson7-practice-compare-1 = displaced_point(p = { $v1 }, n = { $v2 }, n_bumped = { $v3 }, kn = { $kn }, h = { $h })
lesson7-practice-compare-2 = { $v1 } ± { $tol }
lesson7-practice-zero-height-leaves-the-point-where-it-is-1 = displaced_point(p = { $v1 }, n, n_bumped, kn = { $kn }, h = 0)
lesson7-practice-picture-1 = 第 7 课的位移
lesson7-label-level = 层
lesson7-label-model = 模型
lesson7-label-tutor = tutor
lesson7-label-course = 课程
