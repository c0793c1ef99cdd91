# 第 1 课：MVP 变换与视口变换（lessons/lesson1_transforms/）。
lesson1-title = MVP 变换与视口变换
lesson1-formula-1_1-meaning = 一条 4×4 矩阵链，从右到左作用于 (x, y, z, 1)，把模型上的一点送到齐次裁剪空间。
lesson1-formula-1_2-meaning = 模型变换矩阵把网格放进世界，从右到左：T(−c) 把它的中心 c 移到原点，S 缩放它，R 旋转它（步骤中用的顺序）；look-at 先平移 −eye，使相机位于原点，再把相机的右、上、后三个轴转到 x、y、z 上，于是相机朝 −z 看。
lesson1-formula-1_3-meaning = 把长方体 [l, r]×[b, t]×[−f, −n]（n、f > 0 是近、远平面的距离）移到原点，再缩放成 [−1, 1]³：近平面 z = −n 落到 −1，远平面落到 +1。
lesson1-formula-1_4-meaning = 把视锥体挤压成长方体：除以 w = −z 之后，x 和 y 缩小为 n/(−z) 倍，近平面和远平面保持不动，两者之间的深度向远处移动。
lesson1-formula-1_5-meaning = 透视就是先挤压，再做正交的长方体 → 立方体；乘出来就是 OpenGL 的 glFrustum 闭式矩阵。
lesson1-formula-1_6-meaning = 课程框架的视口变换把 NDC 的 x、y ∈ [−1, 1] 拉伸到 [0, W]×[0, H]，y 向上，并保留 z 供深度测试使用；只有写 PNG 时才翻转行，且只翻转一次。
lesson1-formula-1_7-meaning = 除以 w = −z_view（相机前方的深度）正是让远处的东西变小的一步；它不是矩阵，在 P 之后、视口变换之前。
lesson1-formula-1_8-meaning = 由视场角和宽高比得到近平面的边界，即 (1.3) 和 (1.5) 中的 l、r、b、t；n 是近平面的距离（> 0）。
lesson1-formula-1_9-meaning = 课程的幻灯片把 n 和 f 写成 z 坐标（负数），挤压矩阵的最后一行是 (0, 0, 1, 0)，并把近平面映射到 +1。代入 n = −near、f = −far：它等于 (1.4) 乘以 −1，除法之后没有任何点改变；它的正交一步翻转了 z。所以两种约定只差 NDC z 的符号（以及裁剪 w 的符号）：课程中 z 越大越近，OpenGL 中 z 越小越近。
lesson1-formula-1_10-meaning = 法线不是点：切线 t 随 M 变换，而法线必须始终与它垂直，nᵀt = 0。取 n' = (M⁻¹)ᵀn，则 n'ᵀ(Mt) = nᵀM⁻¹Mt = nᵀt = 0。对旋转 (M⁻¹)ᵀ = M；在非均匀缩放下，直接用 M 会让法线偏离表面。
lesson1-summary = 网格是它自己模型空间中的一组点。要给它拍照，每个点都经过同一条 4×4 矩阵链：模型变换矩阵把它放进世界；视图变换矩阵移动世界，使相机位于原点、朝 −z 看；投影变换矩阵和除以 w 把观察体（一个长方体，透视时是一个视锥体）压进标准化设备坐标（NDC）的立方体 [−1, 1]³；最后，课程框架的视口变换矩阵把立方体的 x 和 y 拉伸到 W×H 个像素上，y 向上。透视按课程的方式构造：先把视锥体挤压成长方体（persp→ortho），再做正交的长方体 → 立方体，本课会把乘积与闭式矩阵对照检查。近平面到 NDC z = −1，远平面到 +1。只有写 PNG 时才翻转 y，且只在一处：row = H − 1 − floor(y)。
lesson1-step-1 = 加载网格，构造模型变换矩阵 M = R_y(140°) · S · T(−centre)：把它居中，缩放进半径为 1 的球，再旋转 (1.2)。
lesson1-step-2 = 构造视图变换矩阵 V = look_at(eye, target, up)：先平移 −eye，再把相机的右、上、后三个轴转到 x、y、z 上 (1.2)。
lesson1-step-3 = 由视场角、宽高比 W/H、近平面和远平面构造投影变换 P = M_ortho · M_persp→ortho：t = n·tan(fov_y/2)，r = t·aspect (1.8)，然后是 (1.3, 1.4, 1.5)。课程把同样的矩阵写成 n、f 为负坐标、近平面 → +1 (1.9)。
lesson1-step-4 = 用模型-视图变换矩阵的逆转置来变换法线，而不是矩阵本身 (1.10)。
lesson1-step-5 = 变换每个顶点：p_clip = P · V · M · p (1.1)，其中 w_c = −z_view。
lesson1-step-6 = 除以 w (1.7)，得到立方体 [−1, 1]³ 中的 NDC；立方体之外的部分在屏幕外，或被裁剪掉。
lesson1-step-7 = 做课程框架的视口变换 (1.6)：屏幕像素，y 向上，z 保留给深度测试；光栅化就在这里进行。
lesson1-step-8 = 只在写图像时翻转行：row = H − 1 − floor(y) (1.6)。
lesson1-look-1 = lesson1_spaces.png：世界、观察、NDC 和屏幕空间中的线框。在观察空间中相机位于原点，视锥体沿 −z 展开；在 NDC 中视锥体变成了立方体，模型靠近相机的部分变大了；屏幕面板就是那张二维照片。
lesson1-look-2 = lesson1_frustum.png：从侧面看视锥体：近平面在 n，其上边在 t = n·tan(fov_y/2)，远平面在 f；从眼睛穿过顶点的射线在 y′ = n·y/(−z) 处与近平面相交，y′/t 就是该顶点的 NDC y。
lesson1-look-3 = lesson1_ortho_vs_persp.png：黄色包围盒的平行边在正交画面中保持平行，在透视画面中汇聚；它最近和最远的两条红色竖边只在正交画面中有相同的像素长度。
lesson1-look-4 = lesson1_viewport.png：NDC (−1, −1) 落在左下角（注意是下方）的像素角点 (0, 0)，(1, 1) 落在右上角的 (W, H)；屏幕 y 向上，图像的行向下。
lesson1-look-5 = lesson1_squish.png：挤压之后，穿过眼睛的射线变得平行；近处和远处的切片不动，中间的切片向远处移动。
lesson1-look-6 = lesson1_depth.png：NDC z 是距离的双曲线函数；近平面取 0.1 时，整个模型都被挤到 +1 附近。
lesson1-look-7 = 打印出的矩阵：P 的最后一行是 (0, 0, −1, 0)，它把 −z_view 复制到 w；视口变换的平移在它的最后一列。

# mod.rs：关键数值和打印的矩阵块
lesson1-in-one-line = 每个点都经过同一条 4×4 矩阵链（模型、视图、投影变换），再由视口变换落到像素上。
lesson1-number-model = 模型
lesson1-mod-key-numbers-1 = { $v1 }（{ $v2 } 个顶点，{ $v3 } 个三角形）
lesson1-mod-key-numbers-2 = 模型的包围球（模型空间）
lesson1-mod-key-numbers-3 = 中心 { $v1 }，半径 { $radius }
lesson1-number-image = 图像
lesson1-mod-key-numbers-4 = { $width }×{ $height }（宽高比 { $v3 }）
lesson1-number-camera = 相机
lesson1-mod-key-numbers-5 = 眼睛 { $v1 }，目标 { $v2 }，上方向 { $v3 }
lesson1-number-frustum = 视锥体
lesson1-mod-key-numbers-6 = fov_y { $fov_y }°，近平面 { $near }，远平面 { $far }；近平面 l={ $l } r={ $r } b={ $b } t={ $t }
lesson1-mod-key-numbers-7 = 网格的 NDC x 范围
lesson1-mod-key-numbers-8 = 网格的 NDC y 范围
lesson1-mod-key-numbers-9 = 网格的 NDC z 范围
lesson1-mod-key-numbers-10 = 网格的 w = −z_view 范围（相机前方的深度）
lesson1-mod-key-numbers-12 = 模型原点 → 屏幕（x，y 向上）
lesson1-mod-key-numbers-13 = 模型原点 → 图像（列，行）
lesson1-mod-key-numbers-15 = 最大 |P − 闭式矩阵|
lesson1-mod-blocks-1 = M = world_from_model = R_y({ $yaw }°) · S({ $k }) · T(−c)，c = { $v3 }  (1.2)
lesson1-mod-blocks-2 = V = view_from_world = look_at(eye { $v1 }, target { $v2 }, up +y)  (1.2)
lesson1-mod-blocks-3 = P = clip_from_view = M_ortho · M_persp→ortho（fov { $fov_y }°，宽高比 { $v2 }，近平面 { $near }，远平面 { $far }）  (1.5)
lesson1-mod-blocks-5 = 视口变换 = screen_from_ndc({ $width }, { $height })  (1.6)
lesson1-mod-blocks-6 = P · V · M = clip_from_model  (1.1)
lesson1-mod-blocks-13 = 像素      第 { $v1 } 列，图像行 = { $h } − 1 − { $v3 } = { $v4 }
lesson1-mod-blocks-14 = 一个顶点（视锥体图中的那个，离画面右上角最近）走完整条链  (1.1)

# figures.rs：四个空间和两种投影
lesson1-figures-spaces-figure-1 = 世界：M 之后（画出了相机）
lesson1-figures-spaces-figure-2 = 观察：V 之后，相机在原点
lesson1-figures-spaces-figure-3 = NDC：P 和 ÷w 之后，立方体 [−1, 1]³
lesson1-figures-spaces-figure-4 = 屏幕：视口变换之后，像素
lesson1-figures-spaces-figure-5 = 一个模型，四个空间
lesson1-figures-spaces-figure-6 = 同一个线框依次经过链中的每个矩阵 (1.1)。三维面板由一个外部观察者画出，而不是由相机：世界空间用斜投影（x 向右，y 向上，z 以一半长度指向左下方）；观察空间和 NDC 从相机的右侧看（相机前方的深度向右，y 向上，x 指向读者，以一半长度画向左下方），所以两者中相机都朝右看。世界：由 M 放置的模型，位于 { $eye } 的相机（红点）、它自己的小坐标轴和它的视锥体（橙色，近平面 { $n }，远平面 { $f }）。观察：V (1.2) 把相机移到原点并转向 −z：视锥体向右张开，它的近矩形在 z = −{ $n }，位于相机和 z = −{ $f } 处的远矩形之间。NDC：P (1.3–1.5) 和除法 (1.7) 把视锥体压成立方体：近矩形成了近面 z = −1（橙色，在相机一侧），远矩形成了远面 z = +1；模型靠近相机的一侧（左）画得比远侧大，远侧被视锥体的远端缩得最多。屏幕：视口变换 (1.6) 把 x 和 y 拉伸到 { $w }×{ $h } 个像素，y 向上；z 保留给深度测试。坐标轴：x 红，y 绿，z 蓝。
lesson1-figures-spaces-figure-7 = 网格的 NDC x 范围
lesson1-figures-spaces-figure-8 = 网格的 NDC y 范围
lesson1-figures-spaces-figure-9 = 网格的 NDC z 范围
lesson1-figures-spaces-figure-10 = 画出的边数
lesson1-figures-world-panel-1 = 眼睛 { $v1 }
lesson1-figures-world-panel-2 = 世界空间，斜着看（z 指向左下方）
lesson1-figures-world-panel-3 = 橙色：相机的视锥体；红点：眼睛
lesson1-figures-view-panel-1 = 相机 (0, 0, 0)
lesson1-figures-view-panel-2 = 视线 −z
lesson1-figures-view-panel-3 = 近平面 z = −{ $near }
lesson1-figures-view-panel-4 = 远平面 z = −{ $far }
lesson1-figures-view-panel-5 = 观察空间，从相机右侧看：
lesson1-figures-view-panel-6 = 深度 −z 向右，y 向上，x 指向你
lesson1-figures-ndc-panel-1 = 近面 z = −1
lesson1-figures-ndc-panel-2 = 远面 z = +1
lesson1-figures-ndc-panel-3 = NDC，与观察空间同样的看法：z 向右
lesson1-figures-ndc-panel-4 = (远离相机)，y 向上，x 指向你
lesson1-figures-screen-panel-1 = x (px)
lesson1-figures-screen-panel-2 = y (px)，向上
lesson1-figures-screen-panel-3 = 屏幕：保留 z (NDC) 用于深度
lesson1-figures-annotated-render-1 = 近边
lesson1-figures-annotated-render-2 = 远边
lesson1-figures-annotated-render-3 = { $what } { $v2 } px，深度 { $d }
lesson1-figures-annotated-render-4 = 颜色：观察空间法线，(n + 1)/2 作为 RGB
lesson1-figures-annotated-render-5 = 黄色：模型的包围盒
lesson1-figures-annotated-render-6 = 红色：它最近和最远的竖边
lesson1-figures-projections-figure-1 = 正交 (1.3)
lesson1-figures-projections-figure-2 = 正交：只有 M_ortho
lesson1-figures-projections-figure-3 = 透视 (1.5)
lesson1-figures-projections-figure-4 = 透视：M_ortho · M_persp→ortho
lesson1-figures-projections-figure-5 = 正交与透视
lesson1-figures-projections-figure-6 = 光栅化器从同一个相机画出的同一个模型，按观察空间法线着色（(n + 1)/2 作为 RGB），上面叠画了可见的边。左：正交长方体 [{ $l }, { $r }]×[{ $b }, { $t }]（视锥体在目标处的截面，所以大小一致）：包围盒的平行边保持平行，它最近和最远的竖边（红色）像素长度相同。右：透视：挤压 (1.4) 把 x 和 y 缩小为 near/(−z) 倍，所以平行边汇聚，较近的边画得更长：x 和 y 被除以了深度。每条红边旁边写着它的长度和它中点的深度；两者的比值并不相同，因为相机俯视这个盒子，每条边的倾斜不同。对正对相机的线段，这个规律是精确的：下面的数值给出最近和最远顶点处一小段观察空间 y 方向线段每单位的像素数，它们的比值就是两个深度之比。
lesson1-figures-projections-figure-7 = 透视：最近顶点处每单位的像素数（深度 { $v1 }）
lesson1-figures-projections-figure-8 = 透视：最远顶点处每单位的像素数（深度 { $v1 }）
lesson1-figures-projections-figure-9 = 透视：近/远的大小之比（= 远深度 / 近深度）
lesson1-figures-projections-figure-10 = { $v1 }（深度之比：{ $v2 }）
lesson1-figures-projections-figure-11 = 正交：每单位的像素数，最近 / 最远

# figures_frustum.rs
lesson1-frustum-panel-4 = −z_view：相机前方的深度 →
lesson1-frustum-panel-6 = 近平面 z = −{ $n }
lesson1-frustum-panel-7 = 远平面 z = −{ $f }
lesson1-label-vertex = 顶点
lesson1-frustum-panel-9 = 顶点：y = { $v }，深度 −z = { $d }
lesson1-frustum-panel-13 = 顶点：x = { $v }，深度 −z = { $d }
lesson1-frustum-panel-16 = 眼睛 (0, 0, 0)
lesson1-frustum-panel-17 = 侧视图（y–z），从 +x 看
lesson1-frustum-panel-18 = x–z 平面，从下方（−y）看
lesson1-frustum-frustum-figure-1 = 从侧面看视锥体：t = n·tan(fov_y/2)
lesson1-frustum-frustum-figure-2 = 从下方看：r = t·aspect
lesson1-frustum-frustum-figure-3 = 观察空间，相机在原点朝 −z 看，沿两个经过视线的平面剖开（深度 −z 向右）。左：y–z 平面：视锥体是视场角 fov_y = { $fov }° 所张的楔形，位于距离 n = { $n } 处的近平面（蓝色）和 f = { $f } 处的远平面（橙色）之间；近平面的上边在 t = n·tan(fov_y/2) = { $n }·tan { $half }° = { $t } (1.8)。右：x–z 平面：近平面的右边是 r = t·aspect = { $t }·{ $aspect } = { $r }（aspect = W/H = { $w }/{ $h }）。粉色顶点是模型中离画面右上角最近的顶点（也就是下面的链条块所跟踪的那个），位于观察空间 x = { $x }，y = { $y }，深度 −z = { $d }；从眼睛穿过它的射线与近平面相交于 y′ = n·y/(−z) = { $n }·{ $y }/{ $d } = { $yn } 和 x′ = { $n }·{ $x }/{ $d } = { $xn }（相似三角形：这正是挤压 (1.4) 和除法 (1.7) 对 x 和 y 做的事）。除以近平面的半宽和半高，y′/t = { $yn }/{ $t } = { $ny } 和 x′/r = { $xn }/{ $r } = { $nx } 就是该顶点的 NDC y 和 x：近平面就是那张照片，[−r, r]×[−t, t] 被拉伸到 [−1, 1]²。
lesson1-frustum-frustum-figure-4 = 从侧面看视锥体：n、f、fov、t 和 r
lesson1-frustum-frustum-figure-7 = 顶点（观察空间）
lesson1-frustum-frustum-figure-8 = 在近平面上：x′, y′ = n·(x, y)/(−z)
lesson1-frustum-frustum-figure-9 = 链条中的 p_ndc x, y (1.7)

# figures_viewport.rs
lesson1-viewport-1 = 屏幕 x →（列）
lesson1-viewport-2 = 屏幕 y ↑
lesson1-viewport-3 = (y = 0
lesson1-viewport-3b = 在底边)
lesson1-viewport-4 = 图像列 →
lesson1-viewport-5 = 图像行 ↓
lesson1-viewport-6 = (第 0 行在顶部)
lesson1-viewport-7 = 最高的顶点
lesson1-viewport-8 = y = { $v1 }，从底边数起
lesson1-viewport-9 = 第 { $row } 行，从顶部数起
lesson1-viewport-10 = (1.6)  x = W/2 · (x_ndc + 1),   y = H/2 · (y_ndc + 1),   y 向上
lesson1-viewport-11 = 图像行 = H − 1 − floor(y)（唯一的一次翻转，在写 PNG 时）
lesson1-viewport-12 = 最高的顶点：屏幕 ({ $v1 }, { $v2 }) → 第 { $col } 列，行 = { $h } − 1 − { $v5 } = { $row }
lesson1-viewport-13 = 颜色：观察空间法线 n 作为 RGB，(n + 1)/2
lesson1-viewport-14 = 视口变换：NDC 到像素，y 向上，以及唯一的一次行翻转
lesson1-viewport-15 = 渲染出的 { $w }×{ $h } 画面。课程框架的视口变换矩阵 (1.6) 把 NDC [−1, 1]² 拉伸到 [0, W]×[0, H]：红点标出 NDC 的四个角和原点落在哪里，写作 NDC → 屏幕。屏幕 y 从底边向上增长（绿色），与数学中一样；PNG 则自上而下存储各行（粉色虚线）。两者只在一处相遇，row = H − 1 − floor(y)，在写图像时应用；忘了它，或者应用两次，模型就会上下颠倒。黄色圆环是屏幕上最高的顶点：y 最大，所以行号最小。画面按观察空间法线着色，(n + 1)/2 作为 RGB，正如下方最后一行所写。
lesson1-viewport-16 = NDC (−1, −1) → 屏幕
lesson1-viewport-17 = NDC (1, 1) → 屏幕
lesson1-viewport-18 = 最高的顶点 → 屏幕
lesson1-viewport-19 = 最高的顶点 → 图像（列，行）

# figures_depth.rs：挤压与深度
lesson1-depth-side-panel-1 = 观察空间：视锥体
lesson1-depth-side-panel-2 = 距离 −z →，y ↑
lesson1-depth-side-panel-3 = (1.4) 挤压并 ÷w：一个长方体
lesson1-depth-side-panel-4 = −z′ →，y′ ↑（y 拉伸 ×{ $stretch }）
lesson1-label-eye = 眼睛
lesson1-depth-side-panel-5 = (1.3) 然后到立方体
lesson1-depth-side-panel-6 = z_ndc →，y_ndc ↑
lesson1-depth-side-panel-7 = 橙色：穿过眼睛的射线；淡色：模型
lesson1-depth-side-panel-8 = 橙色：同样的射线，现在平行了
lesson1-depth-side-panel-9 = 橙色：同样的射线
lesson1-depth-squish-figure-1 = 观察空间（侧面）
lesson1-depth-squish-figure-2 = M_persp→ortho 和 ÷w 之后
lesson1-depth-squish-figure-3 = M_ortho 之后：NDC
lesson1-depth-squish-figure-4 = 按课程的方式做透视：先挤压视锥体，再把长方体变成立方体
lesson1-depth-squish-figure-5 = 视锥体、模型（淡色）和若干采样线的侧视图（y–z 平面；深度向右，y 向上）。左：穿过眼睛的橙色射线围成视锥体；彩色切片从近平面 { $n } 到远平面 { $fa } 等距分布，标注的是它们的距离。中：M_persp→ortho (1.4) 加上除法使射线平行，视锥体变成长方体；近处和远处的切片留在原地，中间的切片被推向远平面（标注：它们新的 −z′）。右：M_ortho (1.3) 把长方体映射到正方形 [−1, 1]²：近 → −1，远 → +1。两步合起来就是 M_persp (1.5)。
lesson1-depth-squish-figure-6 = 中间切片：距离
lesson1-depth-squish-figure-7 = 挤压后的中间切片：−z′
lesson1-depth-squish-figure-8 = { $v1 }（被推向远平面 { $far }）
lesson1-depth-squish-figure-9 = 中间切片在 NDC 中：z
lesson1-depth-squish-figure-10 = { $z }（不是 0）
lesson1-depth-depth-panel-1 = 距离 d = −z_view →
lesson1-depth-depth-panel-2 = 模型：d ∈ [{ $v1 }, { $v2 }]
lesson1-depth-depth-panel-3 = = [−1, 1] 的 { $v1 }%
lesson1-depth-depth-panel-4 = 近平面 { $near } → −1
lesson1-depth-depth-panel-5 = 远平面 { $far } → +1
lesson1-depth-depth-panel-6 = NDC z 随距离的变化；蓝：透视，虚线：正交
lesson1-depth-depth-panel-7 = 黄色带：模型的距离范围
lesson1-depth-depth-figure-1 = 本课：近平面 { $n }，远平面 { $f }
lesson1-depth-depth-figure-2 = 本课的相机
lesson1-depth-depth-figure-3 = 课程的：近平面 0.1，远平面 50
lesson1-depth-depth-figure-4 = GAMES101 的相机
lesson1-depth-depth-figure-5 = 近 → −1，远 → +1，以及中间不均匀的分布
lesson1-depth-depth-figure-6 = NDC z 随相机前方距离的变化。两种投影都把近平面送到 −1、远平面送到 +1（红点）。正交的 z（虚线）与距离成线性关系；透视的 z（蓝色）是 (f+n)/(f−n) − 2fn/((f−n)·d)，是 d 的双曲线：[−1, 1] 的大部分都花在紧挨近平面之后的一小段上。黄色带是模型的距离范围 [{ $d_min }, { $d_max }]：用本课的近、远平面，它占深度范围 [−1, 1] 的 { $v3 }%（即它的 z 区间长度的一半，如图中所标）；用课程的近平面 0.1 和远平面 50，它被挤进 +1 附近的 { $v4 }%，这就是为什么近平面取得紧一些对深度精度很重要。
lesson1-depth-depth-figure-7 = 模型的距离范围
lesson1-depth-depth-figure-9 = 模型的 NDC z，近平面 { $n }，远平面 { $f }
lesson1-depth-depth-figure-10 = 模型的 NDC z，近平面 0.1，远平面 50

# checkpoints.rs
lesson1-check-look_at_puts_the_eye_at_the_origin_looking_down_minus_z-about = (1.2) V·eye = 0，V·target 在 −z 上，上方向保持向上
lesson1-check-lecture_perspective_is_the_tutors_with_ndc_z_flipped-about = (1.9) fov 45°，宽高比 1.5，近平面 0.1，远平面 50：P(lecture) = −diag(1, 1, −1, 1)·P，误差不超过 1e-5；近平面上的点 → 这里 z_ndc 为 −1，课程中为 +1；x、y 相同；(1.8) t = 0.1·tan 22.5° = 0.0414214，r = 0.0621320
lesson1-check-a_vertex_lands_on_the_near_plane_at_its_ndc_times_t-about = (1.8, 1.4, 1.7) fov 45°，宽高比 1.5，近平面 1.5：t = 0.621320，r = 0.931981；(0.4, 0.3, −2.5) 与近平面交于 (0.24, 0.18) = (x_ndc·r, y_ndc·t)
lesson1-check-normal_matrix_keeps_normals_perpendicular_under_non_uniform_scale-about = 法线用逆转置矩阵变换
lesson1-check-orthographic_maps_the_box_corners_onto_the_cube-about = (1.3) 长方体的角 → (±1, ±1, ±1)，近平面 → −1
lesson1-check-squish_keeps_near_and_far_planes_and_pushes_the_middle_back-about = (1.4) 近平面和远平面不动，中间向远处移动
lesson1-check-persp_to_ortho_then_ortho_equals_the_closed_form-about = (1.5) M_ortho · M_persp→ortho = glFrustum
lesson1-check-perspective_maps_near_and_far_corners_onto_the_cube-about = (1.5) 视锥体的 8 个角 → (±1, ±1, ±1)
lesson1-check-points_inside_the_frustum_land_inside_the_cube-about = (1.5, 1.7) 内部的点留在内部，外部的点留在外部
lesson1-check-viewport_matrix_is_the_seeds-about = (1.6) 课程框架的矩阵，(−1,−1) → (0,0)，(1,1) → (W,H)
lesson1-check-lessons_chain_agrees_with_the_rasterizers_vertex_stage-about = (1.1) 手工跟踪的链 = vertex_stage + prepare
lesson1-check-model_up_is_up_in_the_image-about = 模型中的 +y 在 PNG 中朝上（没有倒立的奶牛）
lesson1-check-describe-1 = l={ $l } r={ $r } b={ $b } t={ $t } near={ $near } far={ $far }
lesson1-check-look-at-puts-the-eye-at-the-origin-looking-down-minus-z-1 = look_at(eye { $v1 }, target { $v2 }, up +y)
lesson1-check-look-at-puts-the-eye-at-the-origin-looking-down-minus-z-2 = V·eye = (0, 0, 0)；V·target = (0, 0, −{ $dist })；V·up 的 x = 0，y > 0；det R = 1
lesson1-check-look-at-puts-the-eye-at-the-origin-looking-down-minus-z-3 = V·eye = { $v1 }；V·target = { $v2 }；V·up = { $v3 }；det R = { $det }
lesson1-check-look-at-puts-the-eye-at-the-origin-looking-down-minus-z-4 = (1.2) look_at 必须先平移 −eye，再旋转（R · T(−eye)，按这个顺序）；R 的各行是相机的右、上和 −gaze。若第三行用 +gaze，相机会朝 +z 看，模型落到它身后；左手系的叉积（up × gaze）会把 x 镜像。
lesson1-check-normal-matrix-keeps-normals-perpendicular-under-non-uniform-scale-1 = M = S(4, 1, 0.5)·R_z(30°)；平面 x + y = 0，法线 (1, 1, 0)/√2
lesson1-check-normal-matrix-keeps-normals-perpendicular-under-non-uniform-scale-2 = 两条切线上都有 |cos(变换后的法线, 变换后的切线)| = 0
lesson1-check-normal-matrix-keeps-normals-perpendicular-under-non-uniform-scale-3 = 用逆转置时为 { $good }（用 M·n 会得到 { $naive }）
lesson1-check-normal-matrix-keeps-normals-perpendicular-under-non-uniform-scale-4 = 法线不是点：在非均匀缩放下 M·n 会偏离表面。要用模型-视图变换矩阵的 normal_matrix = (M⁻¹)ᵀ（它左上角的 3×3）来变换法线，再重新归一化。
lesson1-check-orthographic-maps-the-box-corners-onto-the-cube-1 = 正交长方体 { $v1 }
lesson1-check-orthographic-maps-the-box-corners-onto-the-cube-2 = 各角 → (±1, ±1, ±1)，近面在 z = −1；长方体中心 (−1, 1, −4.5) → (0, 0, 0)
lesson1-check-orthographic-maps-the-box-corners-onto-the-cube-3 = 最差的角 #{ $k } → { $v2 }；中心 → { $v3 }；误差 { $err }
lesson1-check-orthographic-maps-the-box-corners-onto-the-cube-4 = (1.3) 先把长方体中心平移到原点，再按 2/(r−l)、2/(t−b)、−2/(far−near) 缩放。z 的缩放若为 +2/(far−near)，近平面会到 +1（GAMES101 的符号）；先缩放再平移，中心会按缩放后的量移动。
lesson1-check-squish-keeps-near-and-far-planes-and-pushes-the-middle-back-1 = M_persp→ortho(near 1, far 10)，再 ÷w，作用于 (0.3, −0.2, −1)、(4, 2, −10) 和 (0, 0, −5.5)
lesson1-check-squish-keeps-near-and-far-planes-and-pushes-the-middle-back-2 = (0.3, −0.2, −1) 不变；(4, 2, −10) → (0.4, 0.2, −10)；z = −5.5 → { $expected_mid }（向远处）
lesson1-check-squish-keeps-near-and-far-planes-and-pushes-the-middle-back-3 = (1.4) 挤压矩阵是 [[n,0,0,0],[0,n,0,0],[0,0,n+f,n·f],[0,0,−1,0]]（按行）：x 和 y 变为 n·x 和 n·y，w = −z，第三行必须使 z = −n 和 z = −f 在除法之后保持不动。n·f 或 n+f 的符号写错会移动这两个平面；忘了 w = −z 就不会让远处的东西缩小。
lesson1-check-persp-to-ortho-then-ortho-equals-the-closed-form-1 = 视锥体 { $v1 } 和 { $v2 }
lesson1-check-persp-to-ortho-then-ortho-equals-the-closed-form-2 = M_ortho · M_persp→ortho 与闭式矩阵逐元素相等（|diff| < 1e-5）
lesson1-check-persp-to-ortho-then-ortho-equals-the-closed-form-3 = 最大 |diff| { $err }，出现在 { $v2 }；M_ortho · M_persp→ortho 的各行 { $v3 }
lesson1-check-persp-to-ortho-then-ortho-equals-the-closed-form-4 = (1.5) 乘积必须是 ortho · persp→ortho（先挤压，它在右边）。顺序反了、正交一步中 z 缩放的符号反了、或挤压中 n·f 与 n+f 互换，都会在这里暴露；闭式矩阵的第三行是 (0, 0, −(f+n)/(f−n), −2fn/(f−n))，最后一行是 (0, 0, −1, 0)。
lesson1-check-perspective-maps-near-and-far-corners-onto-the-cube-1 = 视锥体 { $v1 } 和 { $v2 } 的 8 个角
lesson1-check-perspective-maps-near-and-far-corners-onto-the-cube-2 = 每个角 → (±1, ±1, ±1)，近平面 → z = −1，远平面 → +1；例如角 #{ $k } → { $v2 }
lesson1-check-perspective-maps-near-and-far-corners-onto-the-cube-3 = 最差：{ $v2 } 的角 #{ $k } → { $v3 }（误差 { $err }）
lesson1-check-perspective-maps-near-and-far-corners-onto-the-cube-4 = 近平面必须落在 z = −1，远平面落在 +1（OpenGL 的约定，光栅化器的深度测试用的就是它）。近远颠倒说明正交一步 z 缩放的符号错了；只在偏心视锥体上 x 或 y 偏了，说明缺了 (r+l)/2 或 (t+b)/2 的平移；所有坐标都被缩放，说明跳过了除以 w (1.7)。
lesson1-check-points-inside-the-frustum-land-inside-the-cube-1 = { $inside }/{ $total_in } 个内部点在立方体内，{ $outside }/{ $total_out } 个外部点在立方体外
lesson1-check-points-inside-the-frustum-land-inside-the-cube-2 = 内部 { $inside }/{ $total_in }，外部 { $outside }/{ $total_out }；第一个错误：观察空间 { $v5 } → NDC { $v6 }（应在{ $v7 }）
lesson1-check-inside = 内部
lesson1-check-outside = 外部
lesson1-check-points-inside-the-frustum-land-inside-the-cube-3 = 两个测试视锥体内部的 1000 个确定性点，以及刚好在外部的 1000 个点
lesson1-check-points-inside-the-frustum-land-inside-the-cube-4 = { $total_in }/{ $total_in } 个内部点在 [−1, 1]³ 内，{ $total_out }/{ $total_out } 个外部点在它之外
lesson1-check-points-inside-the-frustum-land-inside-the-cube-5 = 经过 P 和除法 (1.7) 之后，视锥体必须恰好是立方体。z 方向太深或太浅：近远颠倒，或 w ≠ −z；只有 x 方向太宽：宽高比用在了 y 而不是 x 上；全都在内部：跳过了除以 w，或者除了两次。
lesson1-check-viewport-matrix-is-the-seeds-1 = viewport(640, 480)；NDC (−1, −1, 0.3)、(1, 1, −0.2)、(0.5, −0.25, 0.7)
lesson1-check-viewport-matrix-is-the-seeds-2 = 各行 [[320,0,0,320],[0,240,0,240],[0,0,1,0],[0,0,0,1]]；(−1,−1) → (0, 0)，(1,1) → ({ $w }, { $h })，z 保留；screen_from_ndc = 该矩阵
lesson1-check-viewport-matrix-is-the-seeds-3 = 各行 { $v1 }；(−1,−1,0.3) → { $v2 }；(1,1,−0.2) → { $v3 }；screen_from_ndc { $v4 }，矩阵 { $v5 }
lesson1-check-viewport-matrix-is-the-seeds-4 = (1.6) 课程框架的矩阵在对角线上是 W/2 和 H/2，在最后一列是 W/2、H/2（一个平移；glam 的 from_cols 接收的是列，所以它是第四个数组）。(−1,−1) 不在 (0,0)：平移缺失或符号错误；W 和 H 互换会在这张非正方形图像上显出来；−H/2 会在这里翻转 y，而那是写图像时的事，不是视口变换的事。
lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-1 = 被跳过：{ $skip }
lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-2 = 一个三角形，M = R_z(20°)·S(1.5, 1, 1)，相机在 (0, 0, 3)，{ $w }×{ $h }
lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-3 = p_clip 和 p_screen 相等；顶点 apex 在 { $v1 }
lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-4 = 最大 |Δ p_clip| { $clip_err }，最大 |Δ p_screen| { $screen_err }；光栅化器的 apex 在 { $theirs }
lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-5 = (1.1) 这条链是 P · V · M · p，从右到左：clip_from_view * view_from_world * world_from_model。从左到右相乘（M · V · P），或在投影变换之前就除以 w，都会得到别的数；除法 (1.7) 在 P 之后、视口变换 (1.6) 之前。
lesson1-check-model-up-is-up-in-the-image-1 = 被覆盖的行 { $top }..{ $bottom }；第 { $top } 行宽 { $top_n } px，第 { $bottom } 行宽 { $bottom_n } px
lesson1-check-model-up-is-up-in-the-image-2 = 图像中没有被覆盖的像素
lesson1-check-model-up-is-up-in-the-image-3 = 一个直立的三角形（顶点 apex 在模型的 +y），渲染为 { $w }×{ $h }，相机在 (0, 0, 3)
lesson1-check-model-up-is-up-in-the-image-4 = apex（屏幕 y { $y }）在上方，第一条被覆盖的行在 { $apex_row }..{ $v3 }；底边（y { $y2 }）在第 { $base_row } ± 1 行；上窄下宽
lesson1-check-model-up-is-up-in-the-image-5 = 这就是“倒立的奶牛”错误：屏幕 y 向上（视口变换把 NDC y = +1 放在 y = H），但 PNG 的行向下，所以翻转 row = H − 1 − y 必须恰好发生一次，就在写图像时。这里要么忘了它，要么做了两次（例如视口变换里用了 −H/2，to_image 里又翻转了一次）。
lesson1-check-lecture-perspective-is-the-tutors-with-ndc-z-flipped-1 = fov_y 45°，宽高比 1.5，近平面 0.1，远平面 50；近平面上的点 (0.02, −0.01, −0.1)
lesson1-check-lecture-perspective-is-the-tutors-with-ndc-z-flipped-2 = t = 0.1·tan 22.5° = 0.0414214，r = 1.5·t = 0.0621320 (1.8)；P(lecture) = −diag(1, 1, −1, 1)·P（±1e-5）；NDC z 为 −1（tutor）和 +1（课程），x 和 y 相同
lesson1-check-lecture-perspective-is-the-tutors-with-ndc-z-flipped-3 = t = { $t }，r = { $r }；元素最大差 { $worst }；tutor 的 NDC { $v4 }，课程的 NDC { $v5 }
lesson1-check-lecture-perspective-is-the-tutors-with-ndc-z-flipped-4 = (1.9) 课程中的 n、f 是坐标（n = −near）；它的挤压矩阵是 (1.4) 乘以 −1，它的正交一步把 z 乘以 2/(n − f) > 0
lesson1-check-a-vertex-lands-on-the-near-plane-at-its-ndc-times-t-1 = fov_y 45°，宽高比 1.5，近平面 1.5，远平面 4.5；p_view = (0.4, 0.3, −2.5)
lesson1-check-a-vertex-lands-on-the-near-plane-at-its-ndc-times-t-2 = t = 0.621320，r = 0.931981；NDC x = 0.24/r = 0.257515，y = 0.18/t = 0.289706（±1e-5）
lesson1-check-a-vertex-lands-on-the-near-plane-at-its-ndc-times-t-3 = t = { $t }，r = { $r }；NDC { $v3 }
lesson1-check-a-vertex-lands-on-the-near-plane-at-its-ndc-times-t-4 = (1.8) t = n·tan(fov_y/2)，r = t·aspect；投影变换必须把 x 乘以 n/(r·(−z))、y 乘以 n/(t·(−z)) (1.5)，除法是除以 w = −z (1.7)

# mistakes.rs：练习的提示
lesson1-mistake-upside-down = 图像上下颠倒：NDC y = +1 必须到屏幕 y = H（这里屏幕 y 向上）；到图像行的那一次翻转 row = H − 1 − y 发生在写 PNG 时（viewport.rs 的 image_row），所以视口变换本身用 +H/2，而不是 −H/2
lesson1-mistake-viewport-hint-1 = 视口变换矩阵被转置了：平移 (W/2, H/2, 0) 应在最后一列，最下面一行是 (0, 0, 0, 1)——glam 的 from_cols_array_2d 接收的是列，所以按行敲进去的矩阵会变成转置
lesson1-mistake-viewport-hint-2 = 视口变换矩阵最下面一行必须是 (0, 0, 0, 1)，这样 w 才保持为 1；你的是 { $v1 }
lesson1-mistake-viewport-hint-3 = 缺了平移 (W/2, H/2)：NDC (0, 0) 必须落在图像中心而不是角上，否则画面的四分之三会落到图像之外
lesson1-mistake-viewport-hint-4 = W 和 H 互换了：x 跨过宽度 W，y 跨过高度 H
lesson1-mistake-viewport-hint-5 = 按 (W − 1)/2 缩放了：NDC ±1 是图像的外边缘 x = 0 和 x = W，而不是两端像素的中心（像素中心在 i + ½）
lesson1-mistake-viewport-hint-6 = 缺了因子 ½：NDC x 的范围是 [−1, 1]，宽度为 2，所以 x_s = (x + 1)·W/2 覆盖 [0, W]
lesson1-mistake-viewport-hint-7 = x_s = (x + 1)·W/2，y_s = (y + 1)·H/2 (1.6)：前两行应为 { $v1 } 和 { $v2 }；你的是 { $v3 } 和 { $v4 }
lesson1-mistake-viewport-hint-8 = 你的把它映射到 [0.1, 50]，就像课程框架那样，而本 tutor 的深度测试不需要这样
lesson1-mistake-viewport-hint-9 = 你的把它映射到 [0, 1]（OpenGL 的窗口深度），而本 tutor 的深度测试不需要这样
lesson1-mistake-viewport-hint-10 = 第三行是 (0, 0, 1, 0)
lesson1-mistake-viewport-hint-11 = z 必须原样通过：深度测试比较的是 NDC z（近 −1，远 +1）；{ $why }；你的第三行是 { $v2 }
lesson1-mistake-perspective-hint-1 = 投影变换矩阵被转置了：glam 的 from_cols_array_2d 接收的是列，所以按行敲进去的矩阵是纸上那个的转置——按列写，或者把它转置
lesson1-mistake-perspective-hint-2 = 乘积的顺序反了：M_persp = M_ortho · M_persp→ortho，先挤压（乘积从右往左作用）
lesson1-mistake-perspective-hint-3 = 每个点的 w 都是 1，所以除以 w 什么也没做，也就没有透视：挤压矩阵 persp→ortho 最下面一行必须是 (0, 0, −1, 0)，得到 w = −z（把 w 强制为 1 正是课程框架 toVector4() 的陷阱）
lesson1-mistake-perspective-hint-4 = w = z_view，在相机前方是负的：最下面一行必须是 (0, 0, −1, 0)，使 w = −z_view，即（正的）深度；w 为负时，除法会把图像转 180°（课程里倒立的奶牛），裁剪（−w ≤ z ≤ w）也会把一切都扔掉
lesson1-mistake-perspective-hint-5 = 产生 w 的最下面一行必须是 (0, 0, −1, 0)，使 w = −z_view；你的是 { $v1 }
lesson1-mistake-perspective-hint-6 = 视场角以角度传进了 tan：先用 to_radians() 转换
lesson1-mistake-perspective-hint-7 = 用了 tan(fov) 而不是 tan(fov/2)：t = near·tan(fov/2) 是近平面高度的一半
lesson1-mistake-perspective-hint-8 = 宽高比用反了：视锥体的宽是高的 W/H 倍，r = t·aspect，aspect = W/H
lesson1-mistake-perspective-hint-9 = 没有用宽高比：x 和 y 按同样的比例缩放，宽图像就会被横向拉伸——r = t·aspect
lesson1-mistake-perspective-hint-10 = 把视场角当成了水平的：它是竖直的，t = near·tan(fov/2)，然后 r = t·aspect
lesson1-mistake-perspective-hint-11 = 长方体按 1/(r − l) 和 1/(t − b) 缩放了：正交的缩放是 2/(r − l)、2/(t − b)，因为立方体 [−1, 1] 宽为 2 (1.3)
lesson1-mistake-perspective-hint-12 = 图像上下颠倒：投影变换和视口变换一样保持 y 向上——NDC y = +1 是近平面的顶边（y 的缩放为 +cot(fov/2)）；到图像行的那一次翻转发生在写 PNG 时
lesson1-mistake-perspective-hint-13 = x 和 y 都取了反，图像转了 180°：挤压矩阵的对角线是 (near, near, …)，near 是正的距离——课程在这条对角线上的 n 是近平面的（负的）z
lesson1-mistake-perspective-hint-14 = x 取了反，图像左右镜像：x 的缩放应为 +near/r
lesson1-mistake-perspective-hint-15 = x 或 y 的缩放不对：前两行应为 { $v1 } 和 { $v2 }（cot(fov/2)/aspect 和 cot(fov/2)）；你的是 { $v3 } 和 { $v4 }
lesson1-mistake-perspective-hint-16 = 深度反了：近平面落在 NDC z = +1，远平面落在 −1，于是深度测试（z 小者胜）保留的是模型的远侧。长方体的 z 从 −near 到 −far：z = −near 必须映射到 −1——课程框架把近平面映射到 +1，互换 near 和 far 也会这样
lesson1-mistake-perspective-hint-17 = 挤压矩阵 z 行的符号错了：near 和 far 取正的距离时，它是 (0, 0, near + far, near·far)，这样 z = −near 和 z = −far 才保持不动
lesson1-mistake-perspective-hint-18 = 挤压矩阵中 near·far 的符号错了：课程的 −n·f 对应 n、f 为两个平面的（负的）z；用正的距离时，z 行是 (0, 0, near + far, +near·far)
lesson1-mistake-perspective-hint-19 = 正交部分没有平移：M_ortho = scale · translate(−centre)，在缩放之前把长方体的中心 (0, 0, −(near + far)/2) 移到原点 (1.3)
lesson1-mistake-perspective-hint-20 = 正交部分先缩放后平移了：M_ortho = scale · translate(−centre)，所以先做平移（乘积从右往左作用）(1.3)
lesson1-mistake-perspective-hint-21 = x、y 和 w 都对，但 z 不对：近平面应落在 NDC z = −1，远平面落在 +1，你的给出 { $v1 } 和 { $v2 }；第三行应为 { $v3 }，你的是 { $v4 }

# practice.rs：练习
lesson1-practice-task-viewport = (1.6) 视口变换矩阵：把 NDC x, y ∈ [−1, 1] 映射到 [0, W] × [0, H]，y 向上；z 保留
lesson1-practice-task-perspective = (1.3)–(1.5) 透视投影变换，参数为以角度表示的竖直视场角、宽高比 W/H，以及近平面和远平面的距离（正数）：近平面 → NDC z = −1，远平面 → +1，w = −z
lesson1-practice-start = viewport：x_s = (x + 1)·W/2，y_s = (y + 1)·H/2，z 不变——按 (W/2, H/2, 1) 缩放，再平移 (W/2, H/2, 0)；glam 的 Mat4::from_cols_array_2d 接收的是列，所以平移是最后一个数组。perspective：t = near·tan(fov/2)（fov 用弧度：to_radians()），r = t·aspect；构造挤压矩阵 persp→ortho（最下面一行 (0, 0, −1, 0)，所以 w = −z）和把长方体 [−r, r] × [−t, t] × [−far, −near] → [−1, 1]³ 的正交矩阵，返回 ortho · squish。
lesson1-practice-picture-caption = 本课的模型经过你的透视投影变换矩阵和视口变换矩阵，按它的法线着色。
lesson1-practice-viewport_maps_ndc_corners_to_the_screen_corners-about = (1.6) 在 640×480 和 90×300 上，NDC (−1, −1) → (0, 0)，(1, 1) → (W, H)，(0, 0) → (W/2, H/2)，z 保留
lesson1-practice-perspective_maps_the_frustum_corners_onto_the_cube-about = (1.5) 对 fov 45°、宽高比 4/3、近平面 0.1、远平面 50，以及另外两个相机（60°, 16/9, 0.5, 20；90°, 3/4, 2, 7）：视锥体的 8 个角落到 (±1, ±1, ±1)，近平面在 z = −1
lesson1-practice-clip_w_is_the_depth_in_front_of_the_camera-about = (1.4) w = −z_view，即沿观察轴的深度：(0.3, −0.2, −7) 得到 w = 7，(−1, 2, −3.5) 得到 w = 3.5
lesson1-practice-nearer_points_get_smaller_depth-about = (1.5) NDC z 随距离增大，所以深度测试（小者胜）保留较近的表面
lesson1-practice-upright_triangle_is_upright_in_the_image-about = (1.6) 一个顶点朝上的三角形经过你的矩阵后，顶点 apex 所在的图像行更高（行号更小）
lesson1-practice-viewport-case-1 = 矩阵与参考实现相同，点却落在别处：它是否含有非有限值？
lesson1-practice-viewport-case-2 = viewport({ $w }, { $h }) 作用于 NDC { $v3 }
lesson1-practice-viewport-case-3 = { $v1 }；矩阵各行 { $v2 }
lesson1-practice-projection-hint-1 = 矩阵的每个元素都与参考实现相差不到 1e-4，检查却失败了：是否有元素不是有限值？
lesson1-practice-corners-case-1 = { $v1 }；8 个视锥体角中最差的是观察空间 { $v2 }
lesson1-practice-corners-case-2 = NDC { $v1 } ± 0.002
lesson1-practice-corners-case-3 = NDC { $v1 }；你的矩阵，各行：{ $v2 }
lesson1-practice-nearer-points-get-smaller-depth-1 = { $v1 }：正前方距离 0.5、2、5、20 处各点的 NDC z
lesson1-practice-nearer-points-get-smaller-depth-2 = 从 −1（近）递增到 +1（远）
lesson1-practice-upright-triangle-is-upright-in-the-image-1 = 对这张图像，两个矩阵都与参考实现相同，行应当是对的：是否有值不是有限值？
lesson1-practice-upright-triangle-is-upright-in-the-image-2 = { $w }×{ $h } 图像，观察空间的 apex (0, 0.6, −3) 和底角 (−0.6, −0.6, −3) 经过你的矩阵
lesson1-practice-upright-triangle-is-upright-in-the-image-3 = apex 所在的行在底边那一行之上（行号从上往下数），且在图像之内
lesson1-practice-upright-triangle-is-upright-in-the-image-4 = apex 在屏幕 { $v1 } → 第 { $apex_row } 行；底角在 { $v3 } → 第 { $base_row } 行
