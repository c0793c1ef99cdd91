# Names and summaries of the shared pipeline's pieces (src/): sample patterns, render, diff and
# trace summaries, errors' details.
pattern-centre = 1 sample, the centre
pattern-grid = { $n }×{ $n } grid
pattern-rotated = 4× rotated grid
# tutor diff's report (src/diff_cmd.rs): a label padded to 14 columns, then its value.
diff-label-within = within { $tol }
diff-label-row-shift = row shift
diff-label-max = max diff
diff-label-wrote = wrote
diff-label-mean = mean |A − B|
diff-row-shift = { $moved } (within { $tol } on A's non-black pixels: { $minus } at −1, { $zero } at 0, { $plus } at +1)
diff-moved-none = 0: B as it is
diff-moved-down-one = +1: B moved 1 row down (B's row r − 1 against A's row r)
diff-moved-up-one = -1: B moved 1 row up (B's row r + 1 against A's row r)
diff-moved-down = +{ $rows }: B moved { $rows } rows down (B's row r − { $rows } against A's row r)
diff-moved-up = -{ $rows }: B moved { $rows } rows up (B's row r + { $rows } against A's row r)
diff-psnr-identical = ∞ dB: the images are identical
diff-psnr = { $db } dB, over all pixels and channels
diff-within-all = { $share } of all { $pixels } pixels ({ $outside } differ by more than { $tol } on some channel)
diff-within-covered = { $share } of the { $pixels } pixels non-black in A ({ $outside } do not)
diff-within-none = — A has no non-black pixel
diff-max = { $diff } at (x, y) = ({ $x }, { $y }), row 0 at the top
diff-mean = { $mean } per channel (0–255)
diff-wrote = { $path } (the largest channel difference per pixel; { $max } and above is pale yellow)
# The heat map's caption.
diff-caption = { $a } vs { $b }{ $shifted }{ $shown }: PSNR { $psnr }; within { $tol }: { $all }% of all
diff-caption-moved-down = moved { $rows } row down
diff-caption-moved-up = moved { $rows } row up
diff-caption-shown = (shown ×{ $scale })
diff-caption-covered = , { $covered }% of A's non-black
diff-colorbar = max channel |A − B|
