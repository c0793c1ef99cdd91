lesson8-title = 反走样：超采样与多重采样
lesson8-formula-8_1-meaning = 像素在哪里采样：中心 (½, ½) 处一个样本，或网格上 N = n² 个，或旋转网格——它的每个样本各占一行一列。每个样本是否被覆盖，用的是与第 2 课像素中心相同的边函数。
lesson8-formula-8_2-meaning = 解析（resolve）：像素显示其样本的平均值，即像素上的盒式滤波。三角形覆盖了 N 个样本中 k 个的边缘像素，得到该三角形颜色的 k/N。
lesson8-formula-8_3-meaning = 多重采样按样本保存覆盖和深度，但对覆盖了某个样本的每个三角形，每个像素只运行一次着色器：在三角形内部比 SSAA 便宜约 N 倍，在边上代价相同，但三角形内部的细节（纹理、高光）每个像素只采样一次。
lesson8-formula-8_4-meaning = 每个样本有自己的深度和颜色：前面的三角形没有覆盖的样本，由后面的三角形赢得。若每个像素只有一个深度，这些样本就会是黑的。
lesson8-summary = 反走样把每条边上由每像素一个样本造成的阶梯抹平。第 2 课只在一个点——像素中心——测试覆盖，所以一个像素要么在三角形内要么不在，边就成了锯齿。超采样（SSAA）在每个像素测试 N 个点 (8.1)，每个点有自己的深度测试和颜色 (8.4)，并显示它们的平均值 (8.2)：边缘像素得到三角形颜色的 k/N。多重采样（MSAA）按样本保存覆盖和深度，但每个像素和三角形只着色一次 (8.3)，代价约为每像素一次着色而不是 N 次。每个像素只存一个值的深度缓冲——课程作业 2 常见的第一次尝试——会在越过另一个三角形的边上留下一条黑缝。
lesson8-step-1 = 在像素内选择 N 个样本位置的图案：课程作业 2 的 2×2 网格、旋转网格，或 4×4 (8.1)。
lesson8-step-2 = 为每个样本保存一个颜色和一个深度：各 N·W·H 个，深度清为 +∞ (8.4)。
lesson8-step-3 = 对每个三角形和像素，在每个样本处运行第 2 课的内部测试；在被覆盖的样本处插值出 z，并与该样本的深度做深度测试 (8.4)。
lesson8-step-4 = SSAA：为每个通过的样本着色。MSAA：每个像素和三角形着色一次，把颜色赋给它赢得的样本 (8.3)。
lesson8-step-5 = 解析：每个像素的颜色是其 N 个样本的平均值，未被覆盖的样本取背景色 (8.2)。
lesson8-look-1 = 图 1：一个样本时，像素要么绿、要么蓝、要么黑，边是阶梯；4 个和 16 个样本时，边缘像素取中间的颜色。
lesson8-look-2 = 图 2：每个点是一个样本，填充为赢得它的三角形的颜色；每个像素的颜色是其各点的平均值。旋转网格把 4 个样本放在 4 个不同的行和列。
lesson8-look-3 = 图 3：SSAA 和 MSAA 给出相同的边；在三角形内部，MSAA 的条纹仍有锯齿，热力图显示内部每像素运行 1 次着色器，边上 2 次。
lesson8-look-4 = 图 4：每个像素一个深度时，蓝色三角形上方的绿色边镶着一圈暗像素；每个样本一个深度时，它与蓝色融合。

lesson8-run-run-1 = 第 8 课要画场景的特写，至少需要 16×16 像素；试试 --size 140x140
lesson8-run-run-2 = 课程作业 2：z = −2 处的绿色三角形在 z = −5 处的蓝色三角形前面
lesson8-run-run-3 = { $v1 }×{ $v2 } 像素

lesson8-figures-jaggies-1 = 红色方框：特写区域
lesson8-figures-jaggies-2 = 1 个样本，{ $v1 }×{ $v2 }
lesson8-figures-jaggies-3 = 1 个样本：{ $v1 } 种颜色，锯齿
lesson8-figures-jaggies-4 = 2×2 SSAA：{ $v1 } 种颜色
lesson8-figures-jaggies-5 = 4×4 SSAA：{ $v1 } 种颜色
lesson8-figures-jaggies-6 = 锯齿，以及抹平它的超采样
lesson8-figures-jaggies-7 = 课程作业 2：绿色三角形在蓝色三角形前面，{ $v1 }×{ $v2 } 像素。每个像素中心一个样本时，像素要么全绿、要么全蓝、要么是黑的，边就成了阶梯（锯齿）。超采样每个像素取 N 个样本 (8.1)，每个样本有自己的深度测试 (8.4)，像素显示它们的平均值 (8.2)：被边穿过的像素得到混合色，即一种颜色的 k/N。特写是第 { $x0 }–{ $x1 } 列、第 { $y0 }–{ $y1 } 行（y 向上），放大 ×{ $ZOOM } 并画出像素网格；1、4、16 个样本时分别有 { $v8 }、{ $v9 }、{ $v10 } 种不同的颜色。
lesson8-figures-jaggies-8 = 特写中不同颜色的数目，1 / 4 / 16 个样本
lesson8-figures-jaggies-9 = 着色器运行次数，1 / 4 / 16 个样本（SSAA）
lesson8-figures-patterns-1 = { $name }：特写中样本混合的像素
lesson8-figures-patterns-2 = { $name }：{ $edge_pixels } 个混合像素
lesson8-figures-patterns-3 = 点：一个样本，填充为赢得其深度测试的三角形：
lesson8-figures-patterns-4 = 绿 = 前面的三角形，蓝 = 后面的；白圈：没有三角形
lesson8-figures-patterns-5 = 像素网格上的采样图案
lesson8-figures-patterns-6 = 图 1 的像素 { $x0 }–{ $x1 } × { $y0 }–{ $y1 }（y 向上），放大 ×{ $zoom }，位于绿色三角形压在蓝色三角形上的右角附近；每个像素是其样本的平均值 (8.2)，混合像素是其样本看到了不同东西的像素。中心的一个样本决定整个像素。2×2 网格（课程作业 2）位于 ((a + ½)/2, (b + ½)/2) (8.1)；接近水平的边一次穿过两个样本，所以只有 3 个层次。Direct3D 的旋转网格让 4 个样本各占一行一列：任何接近水平或竖直的边都有 5 个层次，代价相同。4×4 网格有 17 个层次，每个像素要做 16 次深度测试。
lesson8-figures-msaa-1 = SSAA 4×：在每个样本处着色
lesson8-figures-msaa-2 = MSAA 4×：每个像素和三角形着色一次
lesson8-figures-msaa-3 = 着色器运行次数
lesson8-figures-msaa-4 = MSAA：每像素着色器运行次数 (8.3)
lesson8-figures-msaa-5 = |SSAA − MSAA|
lesson8-figures-msaa-6 = 差，RGB 中的最大值
lesson8-figures-msaa-7 = SSAA 对比 MSAA：按样本算覆盖，每像素着色一次
lesson8-figures-msaa-8 = 两者都用 Direct3D 的 4 个旋转网格样本，并在每个样本处做深度测试 (8.4)；着色器在每个三角形内画约 2 像素宽的斜条纹。SSAA 在每个被覆盖的样本处运行着色器：整幅图共 { $s_total } 次。MSAA 按样本测试覆盖和深度，但每个像素和三角形只在三角形覆盖的第一个样本处运行一次着色器，并把颜色赋给它赢得的所有样本 (8.3)：{ $m_total } 次，少 { $v3 }×。三角形的边结果相同（热力图：三角形内部 1 次，边把像素分开处 2 次）；内部条纹的边仍有锯齿，因为每像素一次着色就是对着色的一次采样。用课程的纯色时，SSAA 与 MSAA 在整幅图上最多相差 { $v4 }；用条纹时最多相差 { $v5 }。
lesson8-figures-msaa-9 = 着色器运行次数，SSAA 4×
lesson8-figures-msaa-10 = 着色器运行次数，MSAA 4×
lesson8-figures-msaa-11 = 最大 |SSAA − MSAA|，纯色
lesson8-figures-msaa-12 = 最大 |SSAA − MSAA|，条纹
lesson8-figures-black-edges-1 = 红圈：像素 { $px }，4 个样本中 { $k } 个为绿
lesson8-figures-black-edges-2 = 每像素一个深度：黑边 ✗
lesson8-figures-black-edges-3 = 每样本一个深度 (8.4) ✓
lesson8-figures-black-edges-4 = 每像素深度缓冲的黑边
lesson8-figures-black-edges-5 = 作业 2 常见的第一次尝试是每个像素只存一个深度：每个三角形单独用 2×2 样本绘制，把它颜色的 k/4 画进它部分覆盖的像素，并在那里写入它的深度。在绿色三角形的边越过蓝色三角形的地方，后面的蓝色三角形于是通不过该像素的深度测试，像素中绿色没有覆盖的部分就一直是黑的：沿边出现一条暗缝（左）。为每个样本保存颜色和深度 (8.4)，最后再取平均 (8.2)，就把绿色与其后的蓝色混合起来（右）。在像素 { $px }，绿色覆盖 4 个样本中的 { $k } 个，蓝色覆盖其余的：每像素深度时 { $v3 }，每样本深度时 { $v4 }（RGB 平均）。
lesson8-figures-black-edges-6 = 缝上的像素
lesson8-figures-black-edges-7 = { $px }，绿色覆盖 4 个中的 { $k } 个
lesson8-figures-black-edges-8 = 它的 RGB 平均，每像素一个深度
lesson8-figures-black-edges-9 = 它的 RGB 平均，每样本一个深度

lesson8-checks-an_edge_pixel_is_covered_by_k_of_its_n_samples-about = (8.1) 位于像素 x = 0.3 处的边覆盖 1 个中的 0 个、4 个中的 2 个（2×2）、16 个中的 4 个（4×4）以及 4 个中的 1 个（旋转网格）样本
lesson8-checks-a_sample_sees_what_lies_at_its_own_position-about = (8.1) (0.2, 0.7) 处的单个样本看到像素 (3, 2) 中 (3.2, 2.7) 附近的小三角形；中心看不到
lesson8-checks-the_pixel_is_the_mean_of_its_samples-about = (8.2) x = 0.3 左边红、右边蓝，4×4 样本：像素为 (0.25, 0, 0.75)
lesson8-checks-supersampled_coverage_approaches_the_triangle_area-about = (8.2) 4×4 样本时，面积 287.3 px² 的三角形的覆盖之和与面积相差不到 0.5%
lesson8-checks-msaa_shades_once_per_pixel_and_triangle-about = (8.3) 由两个三角形组成的 16×16 四边形，4×4 样本：SSAA 着色 4096 次，MSAA 256 + 16 = 272 次
lesson8-checks-msaa_equals_ssaa_for_flat_colours_but_not_for_stripes-about = (8.3) 在作业 2 上，纯色时 MSAA 与 SSAA 在 1e-6 内一致，条纹时相差 > 0.1
lesson8-checks-a_depth_per_sample_leaves_no_black_edge-about = (8.4) 绿色在蓝色之上覆盖 4 个样本中 k 个处：每样本深度得 (k·G + (4 − k)·B)/4，每像素深度只得 k·G/4
lesson8-checks-an-edge-pixel-is-covered-by-k-of-its-n-samples-1 = 1×1 图像，左边 0.3 被覆盖（边在屏幕 x = 0.3）；图案：中心、2×2、4×4、旋转网格
lesson8-checks-an-edge-pixel-is-covered-by-k-of-its-n-samples-2 = 1 个中 0 个（x = 0.5），4 个中 2 个（x = 0.25），16 个中 4 个（x = 0.125），4 个中 1 个（0.125、0.375、0.625、0.875 中的 x = 0.125）
lesson8-checks-an-edge-pixel-is-covered-by-k-of-its-n-samples-3 = 像素 (i, j) 的样本 s 位于 (i + s_x, j + s_y) (8.1)：场景移动 (0.5 − s) 像素，使像素中心落在样本上；移动 s − 0.5 覆盖的是镜像的样本
lesson8-checks-a-sample-sees-what-lies-at-its-own-position-1 = 8×8 图像，三角形 (3.05, 2.6)、(3.35, 2.6)、(3.2, 2.85)，单位为屏幕像素
lesson8-checks-a-sample-sees-what-lies-at-its-own-position-2 = (0.2, 0.7) 处的样本只覆盖像素 (3, 2)；中心样本什么也不覆盖
lesson8-checks-a-sample-sees-what-lies-at-its-own-position-3 = 样本 (0.2, 0.7) 覆盖 { $hits }；中心 { $centre_hits } 个像素
lesson8-checks-a-sample-sees-what-lies-at-its-own-position-4 = 平移必须是 (0.5 − s_x, 0.5 − s_y) 像素，在 NDC 中为 2·(0.5 − s)/W 和 2·(0.5 − s)/H，在裁剪空间中再乘以 w
lesson8-checks-the-pixel-is-the-mean-of-its-samples-1 = 1×1 图像：x = 0.3 左边红、右边蓝；4×4 样本
lesson8-checks-the-pixel-is-the-mean-of-its-samples-2 = 16 个样本全被覆盖；(4·红 + 12·蓝)/16 = (0.250, 0.000, 0.750)
lesson8-checks-the-pixel-is-the-mean-of-its-samples-3 = { $v1 } 个被覆盖；({ $x }, { $y }, { $z })
lesson8-checks-the-pixel-is-the-mean-of-its-samples-4 = (8.2) 像素是其样本的平均值：把 N 个样本颜色相加再除以 N
lesson8-checks-supersampled-coverage-approaches-the-triangle-area-1 = 32×32 图像上的三角形 (3.3, 4.1)、(29.7, 9.9)、(11.2, 27.6)，面积 { $area } px²
lesson8-checks-supersampled-coverage-approaches-the-triangle-area-2 = 4×4 样本的覆盖之和 Σ = { $area } ± 0.5%
lesson8-checks-supersampled-coverage-approaches-the-triangle-area-3 = 1 个样本：{ $one } 个像素；4×4：{ $sixteen }（偏差 { $v3 }%）
lesson8-checks-supersampled-coverage-approaches-the-triangle-area-4 = 平均覆盖之和 (8.2) 是三角形面积的黎曼和；误差大说明有样本落在像素之外或被计了两次
lesson8-checks-msaa-shades-once-per-pixel-and-triangle-1 = 由两个三角形组成、沿对角线 y = x 分开、填满 16×16 图像的四边形；4×4 样本
lesson8-checks-msaa-shades-once-per-pixel-and-triangle-2 = SSAA 256·16 = 4096 次着色器运行；MSAA 256 + 16 = 272 次（每像素一次，16 个对角线像素上两次）
lesson8-checks-msaa-shades-once-per-pixel-and-triangle-3 = SSAA { $ssaa }，MSAA { $msaa }
lesson8-checks-msaa-shades-once-per-pixel-and-triangle-4 = (8.3) 对赢得像素某个样本的每个三角形，MSAA 每像素运行一次着色器，并复制颜色
lesson8-checks-msaa-equals-ssaa-for-flat-colours-but-not-for-stripes-1 = 140×140 的作业 2 三角形，Direct3D 的 4 个旋转网格样本
lesson8-checks-msaa-equals-ssaa-for-flat-colours-but-not-for-stripes-2 = 纯色时最大 |SSAA − MSAA| ≤ 1e-6，约 2 像素宽的斜条纹时 > 0.1
lesson8-checks-msaa-equals-ssaa-for-flat-colours-but-not-for-stripes-3 = 纯色 { $flat }，条纹 { $striped }
lesson8-checks-msaa-equals-ssaa-for-flat-colours-but-not-for-stripes-4 = 每个三角形一种颜色时，每像素着色一次不损失什么 (8.3)；比像素更细的条纹需要每个样本着色一次
lesson8-checks-a-depth-per-sample-leaves-no-black-edge-1 = 140×140 的作业 2，2×2 样本；像素 ({ $x }, { $y })，绿色覆盖 4 个样本中的 { $k } 个，蓝色覆盖其余的
lesson8-checks-a-depth-per-sample-leaves-no-black-edge-2 = 每样本 { $v1 } = ({ $k }·G + { $v3 }·B)/4；每像素 { $v4 } = { $k }·G/4
lesson8-checks-a-depth-per-sample-leaves-no-black-edge-3 = 每样本 { $v1 }，每像素 { $v2 }
lesson8-checks-a-depth-per-sample-leaves-no-black-edge-4 = (8.4) 为每个样本保存深度和颜色；绿色没有覆盖的蓝色样本必须通过它们自己的深度测试
