lesson4-title = Blinn-Phong 模型的各项
lesson4-in-one-line = Blinn-Phong 模型把离开表面一点的光分成三项。
lesson4-formula-4_1-meaning = 环境光：代表场景中来回反弹的光的一个常数；它既不依赖光源的位置，也不依赖法线。
lesson4-formula-4_2-meaning = 漫反射（Lambert）：到达 p 的光 I/r²（r 是到光源的距离），乘以法线与指向光源方向之间夹角的余弦；光源在表面背后时截断为 0。
lesson4-formula-4_3-meaning = 高光：同样的衰减乘以 n 与半程向量夹角的余弦的 p 次方；在 n = h 处最大（ks·I/r²），p 越大高光越小。
lesson4-formula-4_4-meaning = 半程向量，位于指向光源和指向视点的两个单位方向正中间：当表面恰好把光镜面反射进眼睛时，n = h。
lesson4-formula-4_5-meaning = 平直着色（flat）在每个三角形上只计算一次光照 L = La + Ld + Ls，用的是其所在平面的法线：每个面片只有一种颜色。
lesson4-formula-4_6-meaning = Gouraud 着色在顶点处用顶点法线计算 L，再对颜色插值：三角形内部的颜色永远不超过它最亮的顶点，所以比三角形还小的高光会丢失。
lesson4-formula-4_7-meaning = Phong 着色（不是 Phong 反射模型）对法线插值、重新归一化，并在每个像素上计算 L：这正是课程的片元着色器和本课其余部分的做法。
lesson4-summary = Blinn-Phong 把离开表面一点的光分成三项：一个代表场景中来回反弹之光的环境光常数 (4.1)；一个漫反射项，只取决于法线与光线的夹角，并随到光源距离的平方衰减 (4.2)；以及一个高光，在法线与光源和视点之间的半程向量对齐处最大 (4.3, 4.4)。光栅化器把每个像素插值得到的观察空间位置 p 和插值后重新归一化的法线交给片元着色器（这里用透视校正插值；课程用的是朴素插值），src/shading.rs 在那里对每个光源计算各项并相加。场景是课程的：视点 (0, 0, 10)，光源在 (20, 20, 20) 和 (−20, 20, 0)，强度 500，ka = 0.005，kd = (148, 121, 92)/255，ks = 0.7937，p = 150，环境光强度 10。为了让数字与作业一致，保留了课程框架的两个怪癖：光源和视点以观察空间中的数字给出，不经变换就与观察空间的 p 一起使用（所以 (0, 0, 10) 处的“视点”并不是相机，相机在观察空间原点；v 与指向相机的真实方向差几度）；环境光每个光源加一次，共加两次。
lesson4-step-1 = 光栅化模型；对每个像素取 p（插值得到的观察空间位置）和 n = normalize(插值后的法线)（插值的单位法线在顶点之间短于 1）。
lesson4-step-2 = 对每个光源：l = (light − p)/|light − p|，r² = |light − p|²，v = (eye − p)/|eye − p| (4.4)。
lesson4-step-3 = (4.1) La = ka·Ia：完全不需要向量。
lesson4-step-4 = (4.2) Ld = kd·(I/r²)·max(0, n·l)：光源在表面背后时为零。
lesson4-step-5 = (4.4) h = normalize(l + v)，然后 (4.3) Ls = ks·(I/r²)·max(0, n·h)^p。
lesson4-step-6 = 对所有光源把 La + Ld + Ls 相加（课程在循环内加 La，每个光源一次），乘以 255 并截断。
lesson4-step-7 = 在哪里计算：每个三角形一次（平直着色，(4.5)），每个顶点一次再对颜色插值（Gouraud，(4.6)），或每个像素一次、对法线插值（Phong 着色，(4.7)）——最后一种就是课程的片元着色器的做法。
lesson4-step-8 = 注意：(4.3) 没有 n·l > 0 这个因子。视点在前方、光源刚好在地平线之下时，h 仍可能朝外：对 l = (0.6, 0, −0.8) 和 v = (0, 0, 1)，n·h = 0.32，p = 10 时因子为 10⁻⁵，p = 150 时为 10⁻⁷⁵。许多渲染器把 Ls 乘以 (n·l > 0)；课程没有。
lesson4-look-1 = 各项：环境光是平的（处处 0.1 = 2·ka·Ia）；漫反射在 n 朝向光源处最亮，过了明暗分界线为 0；高光是两个小光斑，每个光源一个；总和就是帧里显示的。
lesson4-look-2 = 探测点：h 位于 l 和 v 的正中间；n·h 接近 1，所以探测点在高光中很亮。v 在相机视图中看起来很短，因为它几乎正对相机：侧视图显示了它的长度。
lesson4-look-3 = 指数：对每个 p，峰值都保持 ks·I/r²；只有高光的大小改变，θ½ = acos(0.5^(1/p))（p = 10 时 21°，p = 150 时 5.5°）。
lesson4-look-4 = 衰减：在平面上测得的衰减落在 I/r² 上，距离加倍时为四分之一，而不在 I/r 上。
lesson4-look-5 = 频率：平直着色显出面片；Gouraud 是平滑的，但它的高光只有最亮的顶点那么亮，所以在粗糙的球上高光很暗或消失；Phong 着色在顶点之间找到完整的峰值 ks·I/r²。
lesson4-look-6 = 错误：缺 max(0, ·) 会暗于环境光；I/r 和未归一化的 h 会冲成白色；同样 p 下 Phong 的反射向量给出更小的高光。
lesson4-mod-run-1 = --size { $v1 }x{ $v2 } 对 lesson4 太大，它要画约二十个这么大的面板；每个面板最多 { $max_pixels } 个像素，如 --size 2048x2048
lesson4-mod-run-2 = 衰减图需要 assets/plane.obj
lesson4-mod-run-3 = { $model } 在 { $v2 }x{ $v3 } 的图像中没有覆盖任何像素；请试更大的 --size 或换一个 --model
lesson4-mod-run-4 = { $model }（{ $triangles } 个三角形{ $v3 }）
lesson4-mod-run-5 = 模型矩阵（模型变换）
lesson4-mod-run-6 = 先缩放进单位球，再 rotate_y(140°)·scale(2.5)
lesson4-mod-run-7 = rotate_y(140°)·scale(2.5)，与课程相同
lesson4-mod-run-8 = 图像（每个面板）
lesson4-mod-run-9 = 着色的片元
lesson4-mod-run-10 = 跳过的三角形
lesson4-mod-run-11 = 法线为零或非有限值的片元（未着色）
lesson4-mod-run-12 = La（两个光源）
lesson4-mod-run-13 = Ld（两个光源）
lesson4-mod-run-14 = Ls（两个光源）
lesson4-mod-run-15 = { $name }：红色 最小 … 最大
lesson4-mod-run-16 = 探测像素（x，y 从底部算）
lesson4-mod-run-17 = 探测点 p（观察空间）
lesson4-mod-run-18 = 探测点 n
lesson4-mod-run-19 = 探测点 l（光源 1）
lesson4-mod-run-20 = 探测点 v
lesson4-mod-run-21 = 探测点 h
lesson4-mod-run-22 = 探测点 r²（光源 1）
lesson4-mod-run-23 = 探测点光源 1 的 La、Ld、Ls（RGB）
lesson4-mod-run-24 = 探测点着色结果，两个光源（RGB）
lesson4-mod-run-25 = 在探测点逐项计算
lesson4-mod-worked-probe-1 = p = { $v1 }   n = { $v2 }   视点 eye = { $v3 }
lesson4-mod-worked-probe-light = 光源 { $k } 位于 { $position }，I = { $intensity }
lesson4-mod-worked-probe-light-sum = 光源 { $k }：La + Ld + Ls = { $la } + { $ld } + { $ls } = { $sum }
lesson4-mod-worked-probe-total = 两个光源之和（环境光两次）= { $total }
lesson4-mod-worked-probe-bytes = 以 8 位为单位 { $total }·255 = { $bytes }
lesson4-mod-run-4-computed = ，法线由计算得出
lesson4-label-model = 模型
lesson4-label-interpolation = 插值
lesson4-label-perspective-correct = 透视校正插值
lesson4-label-sum = 总和
lesson4-figures-text-1 = > 3.4·10³⁸（f32 溢出）
lesson4-figures-text-2 = < −3.4·10³⁸（f32 溢出）
lesson4-figures-terms-figure-1 = { $tag } { $name } { $k_text }：红 { $v4 }
lesson4-figures-terms-figure-2 = (4.1)–(4.3) 的三项（每项都是课程两个光源之和）以及它们的总和，即着色器写出的帧。每个分项面板都乘以写在其名字后的因子 k，k = 1/峰值，峰值是该项在任一通道上的最大值，这样峰值显示为满亮度（环境光是常数，变成一片白色）；总和按写出的样子显示，×1，在 1 处截断（{ $clamped } 个像素被截断）。“红”后面的数字是红色通道在模型上的最小值和最大值（对这些颜色，红色也是最大的通道，所以它的最大值就是峰值）。环境光处处为 2·ka·Ia = 2·0.005·10 = 0.1：课程每个光源加一次。两个光源都在表面背后时漫反射为 0；高光是两个小光斑，每个光源一个。
lesson4-figures-terms-figure-3 = La，红色 最小 … 最大
lesson4-figures-terms-figure-4 = Ld，红色 最小 … 最大
lesson4-figures-terms-figure-5 = Ls，红色 最小 … 最大
lesson4-figures-terms-figure-6 = 总和，红色 最小 … 最大
lesson4-figures-terms-figure-7 = 在 1 处截断的像素
lesson4-figures-terms-figure-8 = 绘制的像素
lesson4-figures-terms-figure-9 = 环境光、漫反射和高光，以及它们的总和
lesson4-figures-probe-lines-1 = 探测像素 ({ $x }, { $y })；光源 1 在 (20, 20, 20)，I = { $intensity }
lesson4-figures-probe-lines-2 = p = { $v1 }（观察空间）
lesson4-figures-probe-lines-3 = r² = { $r2 },  I/r² = { $intensity }/{ $r2 } = { $falloff }
lesson4-figures-probe-lines-4 = n·l = { $n_dot_l },  n·h = { $n_dot_h }
lesson4-figures-probe-lines-5 = (n·h)^p = { $n_dot_h }^{ $p } = { $power }
lesson4-figures-probe-lines-6 = (4.1) La = ka·Ia = { $ka }·{ $ia } = { $la }
lesson4-figures-probe-lines-7 = (4.2) Ld = kd·(I/r²)·max(0, n·l) = { $kd }·{ $falloff }·{ $v3 } = { $ld }
lesson4-figures-probe-lines-8 = (4.3) Ls = ks·(I/r²)·max(0, n·h)^p = { $ks }·{ $falloff }·{ $power } = { $ls }
lesson4-figures-probe-lines-9 = 光源 1：La + Ld + Ls = { $la } + { $ld } + { $ls } = { $sum1 }
lesson4-figures-probe-lines-10 = 两个光源：光源 1 + 光源 2 = { $sum1 } + { $sum2 } = { $total }
lesson4-figures-probe-lines-11 = （数值：红色通道，每个都由它上面的数字算出）
lesson4-figures-probe-figure-1 = l   n·l = { $n_dot_l }
lesson4-figures-probe-figure-2 = h   n·h = { $n_dot_h }
lesson4-figures-probe-figure-3 = 相机视图，已着色（总和）
lesson4-figures-probe-figure-4 = 虚线：右边放大的区域
lesson4-figures-probe-figure-5 = 探测点 ({ $x }, { $y })
lesson4-figures-probe-figure-6 = 从 −x 看的侧视图，正交投影（模型调暗）：
lesson4-figures-probe-figure-7 = z_view → 向右，朝向视点；y_view ↑
lesson4-figures-probe-figure-8 = 模型上的探测点
lesson4-figures-probe-figure-9 = n、l、v、h 像模型一样投影，×{ $zoom }
lesson4-figures-probe-figure-10 = 从侧面看同样的箭头
lesson4-figures-probe-figure-11 = 探测点的数值
lesson4-figures-probe-figure-12 = 位于光源 1 高光的侧翼
lesson4-figures-probe-figure-13 = 光源 1 最亮的高光像素（在这个 p 下该模型没有明显的高光）
lesson4-figures-probe-figure-14 = 这就是这个像素在高光项中很亮的原因
lesson4-figures-probe-figure-15 = 所以这里的高光项可以忽略
lesson4-figures-probe-figure-16 = 在探测像素 ({ $x }, { $y })，{ $where_ }：法线 n、指向光源 1 的方向 l、指向视点的方向 v 和半程向量 h，各长 { $length } 个观察空间单位，从探测点插值得到的观察空间位置 p 画出。右上：像模型一样投影到屏幕（放大 ×{ $zoom }）。在那里 v 几乎是一个点，n 和 h 很短，因为它们几乎正对相机；h 落在 l 的方向上，因为加上指向相机的 v 主要改变的是深度。课程的视点 (0, 0, 10) 是在观察空间中使用的，所以 v 与从观察空间原点指向相机的真实方向相差 { $angle_to_camera }°。左下：从 −x 看的正交投影变换侧视图，保持每个箭头的 y 和 z 分量为真实长度（x 分量不显示）。h 位于 l 和 v 的正中间；n·h = { $nh_shown }，n 与 h 之间约 { $v8 }°，得到 (n·h)^{ $p } = { $nh_shown }^{ $p } = { $factor }，{ $bright }。
lesson4-figures-probe-figure-17 = 探测点的 n、l、v 和 h，以及各项的值
lesson4-figures-probe-figure-18 = 探测像素（x，y 从底部算）
lesson4-figures-probe-figure-19 = 光源 1 的 La、Ld、Ls（红）
lesson4-figures-probe-figure-20 = v 与指向相机的真实方向之间的夹角
lesson4-figures-exponents-figure-1 = p = { $p }：总和，×1
lesson4-figures-exponents-figure-2 = ×{ $k }，这一行的比例
lesson4-figures-exponents-figure-3 = p = { $p }：Ls 最大 { $v2 }，{ $shown_as }
lesson4-figures-exponents-figure-4 = p = { $p }：θ½ = acos(0.5^(1/p))；光源 1 的高光 (n·h)^p ≥ ½
lesson4-figures-exponents-figure-5 = { $v1 }°；{ $area } px
lesson4-figures-exponents-figure-6 = 高光面积 p=10 / p=150：测量值，以及 (θ½ 之比)²
lesson4-figures-exponents-figure-7 = { $measured }, { $predicted }
lesson4-figures-exponents-figure-8 = (4.3) 的指数 p 决定高光的大小，而不是它的峰值：在 n = h 处，对每个 p 都有 (n·h)^p = 1，所以三者的峰值都是 ks·I/r²（下一行，共用一个比例 { $v1 }，即 1 除以最大的最大值）。p = 10 的最大值略高，因为它宽的波瓣相互重叠：在它最亮的像素处，光源 1 贡献 { $v2 }，光源 2 再加 { $v3 }。(n·h)^p 在 n 与 h 的夹角为 θ½ = acos(0.5^(1/p)) 时降到一半：p = 10 时 { $v4 }°，p = 50 时 { $v5 }°，p = 150 时 { $v6 }°（课程的值）。光源 1 的高光覆盖 { $v7 } / { $v8 } / { $v9 } 个 (n·h)^p ≥ ½ 的像素；p = 10 与 p = 150 之间的面积比 { $measured } 接近 (θ½ 之比)² = { $predicted }，因为小光斑的面积随其角半径的平方增长。
lesson4-figures-exponents-figure-9 = 高光指数 p = 10、50、150
lesson4-frequencies-coarse-sphere-1 = 一个粗糙的 UV 球（{ $segments } 段 × { $rings } 环，由第 4 课生成）
lesson4-frequencies-frequencies-figure-1 = 青色圆环：Phong 高光的峰值处
lesson4-frequencies-frequencies-figure-2 = { $tag } { $v2 }：总和，×1
lesson4-frequencies-frequencies-figure-3 = 黄点：顶点，即
lesson4-frequencies-frequencies-figure-4 = Gouraud 计算 (4.3) 的地方
lesson4-frequencies-frequencies-figure-5 = 这一行共用一个比例：{ $v1 }，Phong 的峰值
lesson4-frequencies-frequencies-figure-6 = { $v1 }：Ls 峰值 { $peak }，显示 ×{ $k }
lesson4-frequencies-frequencies-figure-7 = { $v1 } 个三角形
lesson4-frequencies-frequencies-figure-8 = Ls 峰值（红，两个光源）：平直、Gouraud、Phong
lesson4-frequencies-frequencies-figure-9 = 正面顶点上最大的 Ls
lesson4-frequencies-frequencies-figure-10 = 从 Phong 的峰值到最近的顶点
lesson4-frequencies-frequencies-figure-11 = { $nearest } px
lesson4-frequencies-frequencies-figure-12 = 同一个 Blinn-Phong (4.1)–(4.4)，在一个只有 { $v1 } 个三角形（{ $v2 } 段 × { $v3 } 环，相隔 22.5°）的球上以三种频率计算，场景是课程的。平直着色 (4.5)：每个三角形一次，在其重心处用面法线：每个面片一种颜色。Gouraud (4.6)：每个顶点一次，光栅化器对颜色插值：平滑，但高光最多只有最亮的顶点那么亮。Phong (4.7)：对法线插值并重新归一化，在每个像素上计算各项，与本课其余部分相同。下一行：只有高光项，三者都乘以同一个比例 { $v4 }，使 Phong 的峰值为纯白，其他的峰值显示它们保留了多少。p = 150 时高光约 11° 宽（θ½ 的两倍），而顶点相隔 22.5°；最近的顶点距 Phong 的峰值 { $nearest } px，所以 Gouraud 的高光峰值为 { $v6 }（任一正面顶点上最大的 Ls，{ $v7 }），而不是 { $v8 }：它在顶点之间丢失了。平直着色的峰值 { $v9 } 是最正对光的面片重心处的值。
lesson4-frequencies-frequencies-figure-13 = 着色频率：平直、Gouraud、Phong
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-1 = Phong 着色：粗糙球上最大的 Ls，与该像素的 p 处较近光源的 ks·I/r² 比较（相差 5% 以内：最近的像素中心离 n = h 一两度）
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-2 = 逐像素着色必须在 n = h 处达到高光的峰值 ks·I/r²：对法线插值、重新归一化，并在每个像素上计算 (4.3) (4.7)
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-3 = Gouraud 着色：最大的 Ls 与正面顶点上最大的 Ls 比较
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-4 = 最多为该顶点的 { $best_vertex }，且至少为它的 90%
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-5 = 插值得到的颜色不能超过其顶点 (4.6)：在顶点处计算，对颜色插值，逐像素什么都不计算
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-6 = 顶点相隔 22.5°、p = 150 的高光宽 11° 时，Gouraud 的峰值与 Phong 的比较
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-7 = 低于 Phong 的 { $phong_peak } 的四分之一
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-8 = 没有顶点落在高光里，所以 Gouraud 必然错过它 (4.6)
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-9 = 平直着色：图像上不同 Ls 值的个数，与三角形个数比较
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-10 = 最多 { $v1 } 个（每个三角形一个），峰值最多为 Phong 的
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-11 = { $facet_values } 个值，峰值 { $flat_peak }
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-12 = 平直着色每个三角形只计算一次，在其重心处用面法线 (4.5)
lesson4-plots-lobe-figure-1 = θ：n 与 h 的夹角，度
lesson4-plots-lobe-figure-2 = max(0, n·h)^p
lesson4-plots-lobe-figure-3 = p = { $p }：θ½ = { $t_half }°
lesson4-plots-lobe-figure-4 = p = { $p } 时的 θ½
lesson4-plots-lobe-figure-5 = 高光波瓣 max(0, n·h)^p 随 n 与 h 夹角的变化
lesson4-plots-lobe-figure-6 = (4.3) 作用在光上的因子，作为 θ（法线与半程向量的夹角，单位向量时 n·h = cos θ）的函数。每条曲线在 θ = 0（n = h）处都为 1；p 越大，波瓣越窄，高光越小。圆点标出 θ½ = acos(0.5^(1/p))，那里因子为一半（虚线）。p = 1 用于对比：它和漫反射的余弦一样宽。
lesson4-plots-falloff-figure-1 = 光源，在平面上方 1 处（其垂足处 r = 1）
lesson4-plots-falloff-figure-2 = Ld = kd·(I/r²)·max(0, n·l)，kd = 1，I = 1，×1
lesson4-plots-falloff-figure-3 = 橙色虚线：采样的那一行
lesson4-plots-falloff-figure-4 = r：到光源的距离
lesson4-plots-falloff-figure-5 = 到达 p 的光
lesson4-plots-falloff-figure-6 = I/r² (4.2)：衰减
lesson4-plots-falloff-figure-7 = I/r：错误
lesson4-plots-falloff-figure-8 = 白点：Ld/(kd·n·l)，来自渲染
lesson4-plots-falloff-figure-9 = 粉点：Ld 本身；虚线：I·(1/r)/r² = 1/r³
lesson4-plots-falloff-figure-10 = 光源在平面上方 1 个单位处
lesson4-plots-falloff-figure-11 = 沿虚线那一行，随 r 变化
lesson4-plots-falloff-figure-12 = 该行上采样的像素
lesson4-plots-falloff-figure-13 = 该行上最大的 |falloff·r² − I|
lesson4-plots-falloff-figure-14 = 最接近 r = 2 的样本：r、衰减、Ld
lesson4-plots-falloff-figure-15 = { $r }, { $f }, { $ld }
lesson4-plots-falloff-figure-16 = 被照亮的平面上的 1/r² 衰减
lesson4-plots-falloff-figure-17 = 一个 6 个单位宽的平面（assets/plane.obj 放大 3 倍），强度 I = 1 的光源放在其中心上方 1 个单位处，位于世界空间，并与几何体一起变到观察空间（不同于课程的光源）。左：漫反射项 (4.2)，kd = 1，显示 ×1。右：对虚线那一行上的每个像素，渲染中到达 p 的光 Ld/(kd·n·l)（白点），随到光源的距离 r 变化：这些点落在 I/r² 上（最大偏差 { $worst }），r = 2 时为四分之一，而不在 I/r 上（灰色虚线，即错误）。Ld 本身（粉色）下降得更快，按 1/r³，因为在平面上 n·l 也等于 1/r。
lesson4-mistake-NoClamp-hint = 缺少 max(0, ·)：表面背后的光源给出负的光 (4.2, 4.3)
lesson4-mistake-OverR-hint = 除以了 r 而不是 r²：衰减是 I/r²，其中 r² = |light − p|² (4.2, 4.3)
lesson4-mistake-NoFalloff-hint = 没有衰减：到达 p 的光是 I/r²，不是 I (4.2, 4.3)
lesson4-mistake-UnnormalizedHalf-hint = h = l + v 没有归一化：|l + v| 最大可到 2，所以 n·h 可能超过 1 (4.4)
lesson4-mistake-PhongReflect-hint = 用了反射向量（Phong，(r·v)^p），而不是半程向量（Blinn-Phong，(n·h)^p）(4.3, 4.4)
lesson4-mistake-HalfIsLight-hint = h 只由 l 构造：h = normalize(l + v) 还需要视线方向 (4.4)
lesson4-mistake-ViewFlipped-hint = v 从视点指向该点：v = normalize(eye − p)，应指向视点 (4.4)
lesson4-mistake-AmbientFromLight-hint = 环境光乘上了 n·l：La = ka·Ia 与光源无关 (4.1)
lesson4-mistake-UnnormalizedLight-hint = l 没有归一化：l = (light − p)/r 是单位向量；直接使用时 n·l 多带一个因子 r，并使 h 偏向光源 (4.2, 4.4)
lesson4-mistake-UnnormalizedView-hint = v 没有归一化：v = (eye − p)/|eye − p| 是单位向量；直接使用时 h 偏向视点 (4.4)
lesson4-mistake-LightFlipped-hint = l 从光源指向该点：l = normalize(light − p)，应从 p 指向光源 (4.2)
lesson4-mistake-FromOrigin-hint = l、r 和 v 是从原点量起的：它们应从着色点出发，l = normalize(light − p)，r = |light − p|，v = normalize(eye − p) (4.2, 4.4)
lesson4-mistake-NoExponent-hint = 缺少指数 p：Ls = ks·(I/r²)·max(0, n·h)^p——正是这个幂让高光变小 (4.3)
lesson4-mistake-CourseExponent-hint = 指数被固定成 150（课程的值）：应把 max(0, n·h) 取传入指数的幂 (4.3)
lesson4-mistake-NoClamp-label = 缺 max(0, ·)
lesson4-mistake-OverR-label = I/r 而不是 I/r²
lesson4-mistake-NoFalloff-label = 没有衰减
lesson4-mistake-UnnormalizedHalf-label = h = l + v，未归一化
lesson4-mistake-PhongReflect-label = Phong：(r·v)^p
lesson4-mistake-HalfIsLight-label = h = l
lesson4-mistake-ViewFlipped-label = v = p − eye
lesson4-mistake-AmbientFromLight-label = 环境光 × n·l
lesson4-mistake-UnnormalizedLight-label = l = light − p，未归一化
lesson4-mistake-UnnormalizedView-label = v = eye − p，未归一化
lesson4-mistake-LightFlipped-label = l = p − light
lesson4-mistake-FromOrigin-label = l、r、v 从原点量起
lesson4-mistake-NoExponent-label = 没有指数
lesson4-mistake-CourseExponent-label = 指数 150
lesson4-term-Ambient-name = 环境光 La
lesson4-term-Diffuse-name = 漫反射 Ld
lesson4-term-Specular-name = 高光 Ls
lesson4-mistakes-diagnose-1 = 你的 { $v1 } 与这个错误的结果相同：{ $v2 }
lesson4-mistakes-mistakes-figure-1 = 正确：按 (4.1)–(4.4) 所写
lesson4-mistakes-mistakes-figure-2 = { $v1 } … { $v2 }（用 f64）
lesson4-mistakes-mistakes-figure-3 = { $label }：红 { $range }
lesson4-mistakes-mistakes-figure-4 = { $label }：红色 最小 … 最大；改变的像素
lesson4-mistakes-mistakes-figure-5 = { $range }; { $n }
lesson4-mistakes-mistakes-figure-6 = n 未重新归一化
lesson4-mistakes-mistakes-figure-7 = 最短的插值法线
lesson4-mistakes-mistakes-figure-8 = h = l + v：最大的 (n·h)^p，用 f64
lesson4-mistakes-mistakes-figure-9 = h = l + v：(n·h)^p 超过 f32 最大值 3.4·10³⁸ 的像素
lesson4-mistakes-mistakes-figure-10 = 常见错误的样子
lesson4-mistakes-mistakes-figure-11 = 左上是按 (4.1)–(4.4) 得到的帧，之后每个面板各带一个错误，全部显示 ×1 并截断，标出截断前红色通道的最小值 … 最大值。没有 max(0, ·) 时，表面背后的光源会减去光：背对某个光源的一侧比环境光还暗，数值变成负的。除以 r 而不是 r² 会让光强了 r 倍（这里 r ≈ 29 和 39），所以几乎全是白的。未归一化的 h = l + v 长度接近 2，所以 (n·h)^150 爆炸成一个白色圆盘：(n·h)^150 达到 { $v1 }，超过 f32 的最大值 3.4·10³⁸，共 { $overflowed } 个像素，浮点渲染在那里存的是 +∞（面板的最大值 { $v3 } 是用 f64 算出的总和）。同样的 p 下，Phong 的反射向量给出更小的高光：r 与 v 的夹角约为 n 与 h 夹角的两倍。用插值法线着色却不重新归一化（最短 { $shortest }）会让顶点之间的高光变暗（{ $n } 个像素改变）。当你的数字重现了其中某个错误时，检查点的提示会指出它。
lesson4-checks-terms_match_hand_computed_values_at_probe_points-about = 三个点上的 La、Ld、Ls 等于手算写出的结果
lesson4-checks-light_behind_the_surface_gives_no_diffuse_or_specular-about = n·l < 0 时 Ld = 0，n·h < 0 时 Ls = 0：没有负的光，没有 NaN（漫反射与高光）
lesson4-checks-specular_peaks_where_n_equals_h-about = 让 n 在 l 和 v 所在的平面内转动，Ls 在 n = h 处达到峰值 ks·I/r²
lesson4-checks-intensity_falls_off_as_one_over_r_squared-about = 到光源的距离加倍，Ld 和 Ls 变为四分之一
lesson4-checks-ambient_is_independent_of_the_light_direction-about = 无论光源在点的四周、远近、前后，La = ka·Ia
lesson4-checks-half_vector_is_unit_and_halfway_between_l_and_v-about = |h| = 1，且 h 在 l 和 v 的平面内与二者成等角
lesson4-checks-the_course_adds_the_ambient_once_per_light-about = 光源都在表面背后时，n 个光源之和为 n·ka·Ia（环境光）
lesson4-checks-gouraud_loses_the_highlight_between_the_vertices-about = 在顶点相隔 22.5° 的球上，Phong 着色的峰值为 ks·I/r²，Gouraud 只到其最亮的顶点，平直着色每个面片一次
lesson4-checks-rendered_sphere_matches_the_formulas_on_the_true_sphere-about = 着色后的球网格与每个像素中心下精确球面上的 Blinn-Phong 一致
lesson4-checks-compare-1 = 为 { $name } 手算 { $v1 }：数值写在 checks.rs 里
lesson4-checks-compare-2 = { $name }：{ $v2 }（{ $channel }）
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-1 = 光源 (3,0,−4)，视点 (0,0,−10)：n·l = −0.8，n·h < 0
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-2 = 光源 (0,4,−3)，视点 (−6,0,−8)
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-3 = 光源刚好在地平线之下，视点在背后
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-4 = 光源在正后方，视点在正前方：l = −v，h 无定义
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-5 = Ld = kd·(I/r²)·max(0, n·l)：把 n·l 截断在 0 (4.2)
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-6 = Ls = ks·(I/r²)·max(0, n·h)^p：取幂之前把 n·h 截断在 0；对 l = −v，h = normalize(0) 是 NaN，max(0, NaN) 仍必须给出 0 (4.3)
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-7 = { $what }：Ld (R)
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-8 = { $what }：Ls (R)
lesson4-checks-specular-peaks-where-n-equals-h-1 = 峰值在 n = l 处：h 只由 l 构造；h = normalize(l + v) (4.4)
lesson4-checks-specular-peaks-where-n-equals-h-2 = 峰值不在 l（60°）和 v（−20°）的正中间：v = normalize(eye − p) 是否指向视点？(4.4)
lesson4-checks-specular-peaks-where-n-equals-h-3 = 峰值靠近 h 但不在 h 处：检查 h = normalize(l + v) (4.4)
lesson4-checks-specular-peaks-where-n-equals-h-4 = 峰值是 ks·I/r = 0.8·25/5：除以了 r 而不是 r² (4.3)
lesson4-checks-specular-peaks-where-n-equals-h-5 = 峰值是 ks·I = 0.8·25：没有衰减，到达 p 的光是 I/r² (4.3)
lesson4-checks-specular-peaks-where-n-equals-h-6 = 峰值超过 ks·I/r²：h = l + v 没有归一化，所以 n·h > 1 (4.4)
lesson4-checks-specular-peaks-where-n-equals-h-7 = 在 n = h 处 (n·h)^p = 1，所以峰值必须是 ks·I/r² = 0.8·25/25 = 0.8：检查衰减 I/r² (4.3)
lesson4-checks-specular-peaks-where-n-equals-h-8 = Ls 最大处 n 的角度（从 +z 起的度数）；l 在 60°，v 在 −20°
lesson4-checks-specular-peaks-where-n-equals-h-9 = 峰值处的 Ls，ks = 0.8，I/r² = 1
lesson4-checks-intensity-falls-off-as-one-over-r-squared-1 = 比值是 ½：除以了 r 而不是 r² (4.2, 4.3)
lesson4-checks-intensity-falls-off-as-one-over-r-squared-2 = 比值是 1：没有衰减，到达 p 的光是 I/r² (4.2, 4.3)
lesson4-checks-intensity-falls-off-as-one-over-r-squared-3 = 比值是 { $ratio }：衰减必须是 I/r²，其中 r² = |light − p|² (4.2, 4.3)
lesson4-checks-intensity-falls-off-as-one-over-r-squared-4 = Ld(r = { $v1 }) / Ld(r = { $d })，光源沿 n
lesson4-checks-intensity-falls-off-as-one-over-r-squared-5 = Ls(r = { $v1 }) / Ls(r = { $d })，光源沿 n
lesson4-checks-intensity-falls-off-as-one-over-r-squared-6 = r = 8、I = 16、kd = 0.25 时的 Ld (R)
lesson4-checks-ambient-is-independent-of-the-light-direction-1 = 光源在 { $position }，n = { $n }，视点 = { $eye }
lesson4-checks-ambient-is-independent-of-the-light-direction-2 = 这里 La 为 0：无论光源如何，环境光都是 ka·Ia (4.1)
lesson4-checks-ambient-is-independent-of-the-light-direction-3 = La 随光源变化了：它是 ka·Ia，没有 n·l，也没有 I/r² (4.1)
lesson4-checks-ambient-is-independent-of-the-light-direction-4 = 在 104 个光源 × 2 个视点 × 2 条法线上最大的 |La − ka·Ia|（在 { $v1 }）
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-1 = p = { $p }，光源 { $light }，视点 { $eye }
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-2 = |h| = |l + v|：h = l + v 没有归一化 (4.4)
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-3 = 除非 l = v，h = (l + v)/2 不是单位向量：应除以 |l + v| (4.4)
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-4 = h 必须是单位向量：h = (l + v)/|l + v| (4.4)
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-5 = { $what } 处的 |h|
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-6 = { $what } 处的 angle(h, l) − angle(h, v)，单位为度
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-7 = h 必须平分 l 和 v：l 和 v 是否都是单位向量、都从 p 指向外？(4.4)
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-8 = { $what } 处的 h·(l × v)，即离开 l、v 平面的分量
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-9 = h 必须位于 l 和 v 的平面内：h = normalize(l + v) (4.4)
lesson4-checks-the-course-adds-the-ambient-once-per-light-1 = 环境光总共只加了一次；课程的框架在光源循环内加它，每个光源一次
lesson4-checks-the-course-adds-the-ambient-once-per-light-2 = 总和低于环境光：表面背后的光源减去了光；(4.2) 中缺少 max(0, ·)
lesson4-checks-the-course-adds-the-ambient-once-per-light-3 = 表面背后的光源增加了光：(4.2)/(4.3) 中缺少 max(0, ·)，或在 (4.3) 中用了 Phong 的反射向量
lesson4-checks-the-course-adds-the-ambient-once-per-light-4 = 所有光源都在表面背后时，总和只有环境光，每个光源一次 ka·Ia
lesson4-checks-the-course-adds-the-ambient-once-per-light-5 = { $count } 个光源在表面背后：总和 (R)
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-1 = 球体资源文件
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-2 = 请在仓库中运行，或设置 TUTOR_ASSETS
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-3 = 比较的像素
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-4 = 多于 1000
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-5 = 球没有渲染在预期的位置：检查场景的矩阵
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-6 = 插值得到的 p 与精确球面点之间的最大距离
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-7 = 着色点必须是插值得到的观察空间位置（varyings.p_view），而不是顶点或世界空间中的点
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-8 = 所有像素上最大的 |shaded − exact|（最差处在 { $worst_at }）
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-9 = 若其他检查点都通过：在插值得到的观察空间 p 处用 n = normalize(插值后的法线) 着色；未归一化的法线会让高光最多暗 0.19
lesson4-practice-point-a = 点 A（光源 (0, 0, 5)，I = 25，视点 (0, 0, 10)，n = +z，p = 0，指数 10）
lesson4-practice-point-b = 点 B（光源 (3, 0, 4)，I = 50，视点 (0, 0, 10)，n = +z，p = 0，指数 10）
lesson4-practice-point-c = 点 C（p = (1, 1, 1)，n = (0, 0.6, 0.8)，光源 (1, 5, 4)，I = 100，视点 (1, 1, 3)，指数 4）
lesson4-practice-point-behind = p = 0，n = +z，光源 (1, 0, −3) 在表面之下，I = 10，视点 (−1, 0.5, 1)，指数 2
lesson4-practice-point-above = p = 0，n = +z，光源 I = 16 在正上方
lesson4-practice-task-ambient = (4.1) La = ka·Ia
lesson4-practice-task-diffuse = (4.2) Ld = kd·(I/r²)·max(0, n·l)，l 是从 p 指向光源的单位向量，r 是其距离
lesson4-practice-task-specular = (4.3), (4.4) Ls = ks·(I/r²)·max(0, n·h)^p，h = normalize(l + v)，v 是从 p 指向视点的单位向量
lesson4-practice-start = 环境光 ambient 是一个乘积（Vec3 * Vec3 按分量相乘）。漫反射 diffuse 和高光 specular：to_light = light.position − p，r² = to_light.length_squared()，l = to_light / r（单位向量），到达的光是 light.intensity / r²。diffuse：kd · arriving · n.dot(l).max(0.0)。specular：v = (eye − p).normalize()，h = (l + v).normalize()，ks · arriving · n.dot(h).max(0.0).powf(exponent)。
lesson4-practice-picture-caption = 本课的模型放在课程的场景中（两个光源，视点在 z = 10），用你的 ambient + diffuse + specular（环境光 + 漫反射 + 高光）照亮。
lesson4-practice-ambient_is_ka_times_ia-about = (4.1) ka = (0.1, 0.2, 0.3)，Ia = (2, 4, 0.5) 给出 La = (0.2, 0.8, 0.15)
lesson4-practice-diffuse_matches_hand_computed_values-about = (4.2) 在三个算好的点上：kd·1、kd·1.6 和 kd·3.84，kd = (0.25, 0.5, 1)
lesson4-practice-specular_matches_hand_computed_values-about = (4.3) 在同样的点上：0.5、0.59049 和 1.874048
lesson4-practice-light_behind_gives_no_diffuse_or_specular-about = (4.2), (4.3) 表面之下的光源给出的漫反射和高光恰好为零
lesson4-practice-light_falls_off_as_one_over_r_squared-about = (4.2) 把正上方的光源从距离 2 移到 4，漫反射项除以 4
lesson4-practice-hint-1 = 你的 { $v1 } 与 { $v2 } 个错误的结果相同，它们在这里给出相同的 { $v3 }（你的 { $v4 } 无法区分它们）：{ $v5 }
lesson4-practice-expected-text-1 = 在这个点 l = normalize(light − p) = { $v1 }，r² = |light − p|² = { $r2 }，n·l = { $v3 }：kd·(I/r²)·max(0, n·l) = { $v4 } (4.2)
lesson4-practice-expected-text-2 = 在这个点 l = { $v1 }，v = normalize(eye − p) = { $v2 }，h = normalize(l + v) = { $v3 }，n·h = { $v4 }，r² = { $r2 }：ks·(I/r²)·max(0, n·h)^p = { $v6 } (4.3), (4.4)
lesson4-practice-compare-1 = { $v2 } 处的漫反射 diffuse(kd = { $v1 }, …)
lesson4-practice-compare-2 = { $v1 } 处的高光 specular(ks = 0.5, …)
lesson4-practice-ambient-is-ka-times-ia-1 = 缺少 Ia：La = ka·Ia (4.1)
lesson4-practice-ambient-is-ka-times-ia-2 = 缺少 ka：La = ka·Ia (4.1)
lesson4-practice-ambient-is-ka-times-ia-3 = 相加而不是相乘：La = ka·Ia，按分量相乘 (4.1)
lesson4-practice-ambient-is-ka-times-ia-4 = 写死了课程的 Ia = (10, 10, 10)：应使用传入的环境光强度，La = ka·Ia (4.1)
lesson4-practice-ambient-is-ka-times-ia-5 = La = ka·Ia，两个颜色按分量的乘积 (4.1)：这里为 { $v1 }
lesson4-practice-ambient-is-ka-times-ia-6 = 环境光 ambient(ka = { $v1 }, Ia = { $v2 })
lesson4-practice-light-behind-gives-no-diffuse-or-specular-1 = { $v1 } 处的漫反射和高光
lesson4-practice-light-behind-gives-no-diffuse-or-specular-2 = 漫反射 (0, 0, 0)，高光 (0, 0, 0)
lesson4-practice-light-behind-gives-no-diffuse-or-specular-3 = 漫反射 { $v1 }，高光 { $v2 }
lesson4-practice-light-falls-off-as-one-over-r-squared-1 = 漫反射，kd = (0.25, 0.5, 1)，n = +z，p = 0，光源 I = 16 在正上方距离 2 处，然后 4
lesson4-practice-light-falls-off-as-one-over-r-squared-2 = (1, 2, 4)，然后 (0.25, 0.5, 1)：比值为 4
lesson4-practice-light-falls-off-as-one-over-r-squared-3 = { $v1 }，然后 { $v2 }：比值为 { $ratio }
lesson4-practice-hint-or = ；或
lesson4-frequency-Flat-name = 平直着色
lesson4-frequency-Gouraud-name = Gouraud
lesson4-frequency-Phong-name = Phong
lesson4-checks-point-a = 点 A（光源和视点在正上方）
lesson4-checks-point-b = 点 B（光源与 n 成 37°）
lesson4-checks-point-c = 点 C（倾斜的法线）
