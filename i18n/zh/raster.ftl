# tutor raster (src/raster_cmd.rs): its summary and the texts of its debug images.
raster-texture-unusable = { $scene }：它的纹理（"texture"）{ $texture } 无法使用（路径相对于场景文件）
raster-summary-scene = { $path }：{ $w }×{ $h }，三角形 { $triangles } 个
raster-summary-skipped = 被裁剪 { $clipped }，跳过 { $skipped }（非有限值 { $non_finite }，在近平面之后 { $behind }，在远平面之外 { $beyond }，在视体之外 { $outside }，退化 { $degenerate }）
raster-summary-covered = { $pixels } 个像素中覆盖了 { $covered } 个；深度测试前共 { $fragments } 个片元（count.npy 之和），着色 { $shaded } 个
raster-summary-texture = 纹理 { $path }（{ $w }×{ $h }）
raster-tri-title = 三角形：id 缓冲，第 0 行在顶部
raster-tri-counts = { $triangles } 个三角形，{ $pixels } 个像素中覆盖了 { $covered } 个
raster-tri-colour = 颜色：通过深度测试胜出的三角形（id.npy）
raster-tri-number = 数字：三角形的序号，标在其重心处
raster-tri-too-many = 三角形太多，不逐个编号
raster-tri-yellow = 黄色：屏幕上的边
raster-tri-cyan = 青色：被裁剪切开的三角形的各块（切开了 { $clipped } 个）
raster-tri-skipped = 被跳过、没有画出：{ $list }
raster-skip-non-finite = 非有限值
raster-skip-behind-near = 在近平面之后
raster-skip-beyond-far = 在远平面之外
raster-skip-outside = 在视体之外
raster-skip-degenerate = 面积为零
raster-skip-culled = 被剔除
raster-depth-title = 深度：胜出者的窗口深度 (z_ndc + 1)/2
raster-depth-bar = 深度
raster-depth-span = 被覆盖的像素范围为 { $lo } … { $hi }（暗 = 近）
raster-depth-uncovered = 未覆盖的像素保存 1.0（画成背景）
raster-depth-affine = (3.4) z_ndc 在屏幕空间中是仿射的：
raster-depth-exact = 屏幕权重能精确地插值它
raster-attr-title = 属性：透视校正插值与屏幕空间插值
raster-attr-bar = |差|
raster-attr-persp = attr_persp：透视校正插值 (3.2)
raster-attr-naive = attr_noperspective：屏幕空间 (3.1)
raster-attr-diff = attr 上最大的 |persp − noperspective|
raster-attr-rgb = rgb = attr[0..3]，显示时截断到 0..1（.npy 文件保留原始值）
raster-attr-largest = 最大差 { $max }（红圈）在第 { $col } 列、第 { $row } 行，即数组 [{ $row }, { $col }]；所有 w 相等处它为 0
raster-tex-title = 纹理：最近邻与双线性插值
raster-tex-nearest = tex_nearest (5.1)
raster-tex-linear = tex_linear：双线性插值 (5.3)
raster-tex-sampled = 在透视校正插值的 (u, v) = (attr[0], attr[1]) 处采样的 { $w }×{ $h } 纹理
raster-tex-uv = u 从左到右，v 从下到上；超出范围的 uv 截断到边缘
