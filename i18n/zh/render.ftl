# 共享管线各部分（src/）的名称和摘要：采样图案，render、diff、trace 的摘要，错误详情。
pattern-centre = 1 个样本，像素中心
pattern-grid = { $n }×{ $n } 网格
pattern-rotated = 4× 旋转网格
