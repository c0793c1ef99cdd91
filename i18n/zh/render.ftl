# 共享管线各部分（src/）的名称和摘要：采样图案，render、diff、trace 的摘要，错误详情。
pattern-centre = 1 个样本，像素中心
pattern-grid = { $n }×{ $n } 网格
pattern-rotated = 4× 旋转网格
# tutor diff's report (src/diff_cmd.rs): a label padded to 14 columns, then its value.
diff-label-within = 容差 { $tol } 内
diff-label-row-shift = 行偏移
diff-label-max = 最大差
diff-label-wrote = 已写出
diff-label-mean = 平均 |A − B|
diff-row-shift = { $moved }（A 的非黑像素中容差 { $tol } 内的比例：−1 时 { $minus }，0 时 { $zero }，+1 时 { $plus }）
diff-moved-none = 0：B 保持原样
diff-moved-down-one = +1：B 下移 1 行（B 的第 r − 1 行对 A 的第 r 行）
diff-moved-up-one = -1：B 上移 1 行（B 的第 r + 1 行对 A 的第 r 行）
diff-moved-down = +{ $rows }：B 下移 { $rows } 行（B 的第 r − { $rows } 行对 A 的第 r 行）
diff-moved-up = -{ $rows }：B 上移 { $rows } 行（B 的第 r + { $rows } 行对 A 的第 r 行）
diff-psnr-identical = ∞ dB：两幅图像完全相同
diff-psnr = { $db } dB，针对所有像素和通道
diff-within-all = 全部 { $pixels } 个像素中的 { $share }（{ $outside } 个像素在某个通道上相差超过 { $tol }）
diff-within-covered = A 中 { $pixels } 个非黑像素中的 { $share }（{ $outside } 个不在容差内）
diff-within-none = — A 没有非黑像素
diff-max = { $diff }，位于 (x, y) = ({ $x }, { $y })，第 0 行在顶部
diff-mean = 每通道 { $mean }（0–255）
diff-wrote = { $path }（每个像素最大的通道差；{ $max } 及以上为淡黄色）
# The heat map's caption.
diff-caption = { $a } 对比 { $b }{ $shifted }{ $shown }：PSNR { $psnr }；容差 { $tol } 内：全部像素的 { $all }%
diff-caption-moved-up = 上移 { $rows } 行
diff-caption-moved-down = 下移 { $rows } 行
diff-caption-shown = （放大 ×{ $scale } 显示）
diff-caption-covered = ，A 中非黑像素的 { $covered }%
diff-colorbar = 最大通道 |A − B|
