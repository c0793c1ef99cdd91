lesson5-title = Texture mapping
lesson5-formula-5_1-meaning = The texel (column i, row j from the top) that holds (u, v): u·W counts texels from the left edge. Clamping keeps the index inside the image, so uv outside [0, 1] reads the edge texel instead of index −1 or W.
lesson5-formula-5_2-meaning = v runs up the texture (OBJ's and GAMES101's convention) but image rows run down, so the row counts (1 − v)·H from the top. Without the flip the texture appears upside down.
lesson5-formula-5_3-meaning = Bilinear filtering: texel centres sit at +0.5, so subtracting 0.5 measures from centre to centre; the four texels around the point are blended by the weights (1−s)(1−t), s(1−t), (1−s)t, st, which sum to 1. Indices past the edge are clamped (clamp to edge).
lesson5-formula-5_4-meaning = The texture colour becomes the diffuse coefficient of Blinn-Phong (lesson 4): the lights still decide how bright a point is, the texture decides what colour it reflects; ka and ks stay constant, so highlights keep the light's colour.
lesson5-formula-5_5-meaning = A mipmap: level 0 is the texture, each further level half as wide and high, each of its texels the mean of the 2×2 texels below it, down to one texel (a 1024² texture has 11 levels).
lesson5-formula-5_6-meaning = How many level-0 texels one pixel spans: the uv step to the neighbouring pixel, in texels, the longer of the two directions. The course's lecture draws it as the pixel's footprint in the texture.
lesson5-formula-5_7-meaning = The level whose texels are the pixel's size: a footprint of 4 texels reads level 2, whose texels each average 4×4 texels of level 0.
lesson5-formula-5_8-meaning = Trilinear filtering: bilinear (5.3) on the two levels around D, blended by D's fraction, so the level changes smoothly from pixel to pixel instead of in visible bands.
lesson5-summary = A texture gives every point of a surface its own colour. Each vertex carries texture coordinates (u, v), u left to right and v bottom to top across the image; the rasterizer interpolates them perspective-correctly (lesson 3) to every pixel, and the lookup turns the pixel's (u, v) into a texel: column ⌊u·W⌋ and row ⌊(1 − v)·H⌋ (5.1), the v flipped because image rows run top-down (5.2). uv outside [0, 1] is clamped to the edge texel, never an index −1 or W. Nearest filtering returns that one texel; bilinear filtering blends the four texel centres around the point (5.3), which matters when a texel covers many pixels. The colour found becomes kd in Blinn-Phong (5.4). The course's framework (`Texture::getColor`) does not clamp: a uv just outside [0, 1] reads the next row of the image or memory outside it, so clamp before the lookup. When instead one pixel covers many texels (minification: a plane receding to the horizon), one texel or four cannot stand for them all and the texture aliases; a mipmap keeps the texture at halved sizes (5.5) and each pixel reads the level whose texels match its footprint (5.6), (5.7), blending two levels (5.8).
lesson5-step-1 = Load a model whose vertices have uvs (OBJ `vt` lines) and a W×H texture.
lesson5-step-2 = The vertex stage passes each vertex's uv on with its position and normal.
lesson5-step-3 = Rasterize; at each covered pixel interpolate uv perspective-correctly (lesson 3, (3.2)).
lesson5-step-4 = Clamp u and v to [0, 1]; the texel is column ⌊u·W⌋, row ⌊(1 − v)·H⌋, clamped to W − 1 and H − 1 (5.1), (5.2).
lesson5-step-5 = Nearest: take that texel. Bilinear: shift by −0.5 to texel centres, take the 2×2 texels around the point and blend them with the weights s, t (5.3).
lesson5-step-6 = Use the colour as kd in Blinn-Phong, with the lights, ka and ks as in lesson 4 (5.4).
lesson5-step-7 = For minification, build the mipmap once: each level the 2×2 means of the one below, down to 1×1 (5.5).
lesson5-step-8 = After the draw, take each pixel's uv step to its right and upper neighbours, in texels; L is the longer (5.6) and D = log2 L (5.7).
lesson5-step-9 = Read bilinear on levels ⌊D⌋ and ⌊D⌋ + 1 and blend them by D − ⌊D⌋ (5.8).
lesson5-look-1 = Figure 1: the texture decides the colour, the lights the brightness; the specular highlight stays white.
lesson5-look-2 = Figure 2: one triangle in both spaces. Its three uvs span a patch of the texture; the marked pixel's interpolated uv lands in the highlighted texel, whose colour the pixel shows.
lesson5-look-3 = Figure 3: with texels larger than pixels, nearest gives flat 7×7 blocks and bilinear smooth ramps; the difference is 0 at texel centres (rings) and largest on texel borders.
lesson5-look-4 = Figure 4: outside the outlined [0, 1]² the edge texels are repeated as stripes, and each corner texel fills its whole corner; "repeat", shown for comparison, would tile the texture instead; the course's unclamped getColor reads the neighbouring row right and left of the square, and magenta (outside the image) above and below it.
lesson5-look-5 = Figure 5: only with the flip does the checker's blue square, uv (0, 0), land at the bottom-left.
lesson5-look-6 = Figure 6: far away nearest and bilinear turn the checker into moiré; trilinear turns it grey, its mean. The level map grows toward the horizon; near the camera it is 0 (magnification).

# mod.rs
lesson5-run-run-1 = lesson 5 (texture mapping)
lesson5-run-run-2 = { $v1 } ({ $v2 } vertices, { $v3 } triangles)
lesson5-run-run-3 = { $width } × { $height } texels
lesson5-run-run-4 = uvs outside [0, 1]
lesson5-run-run-5 = { $outside } of { $v2 } ({ $v3 }%)
lesson5-run-run-6 = uv range
lesson5-run-run-7 = chosen triangle
lesson5-run-run-8 = none: no triangle of the model is visible
# figures.rs
lesson5-figures-textured-model-1 = Blinn-Phong, kd = grey (lesson 4)
lesson5-figures-textured-model-2 = texture(u, v) alone, unlit
lesson5-figures-textured-model-3 = Blinn-Phong, kd = texture(u, v) (5.4)
lesson5-figures-textured-model-4 = The textured model
lesson5-figures-textured-model-5 = Left: Blinn-Phong with one grey kd, as in lesson 4. Middle: the colour the texture lookup returns at each pixel's perspective-correct (u, v), bilinear, unlit. Right: that colour used as kd (5.4): shading from the left panel, colour from the middle one. The highlight stays white because ks is not textured. Model turned { $v1 }° about y, camera { $v2 } units away and { $v3 }° above, { $v4 }×{ $v5 } px.
lesson5-figures-textured-model-6 = covered pixels
lesson5-figures-textured-model-7 = triangles drawn / skipped
lesson5-figures-textured-model-8 = filter of figure 1
lesson5-figures-textured-model-9 = bilinear (5.3)
lesson5-figures-footprint-1 = uv space: the texture, v up (5.2)
lesson5-figures-footprint-2 = uv space, zoomed: P → texel ({ $v1 }, { $v2 }) (5.1)
lesson5-figures-footprint-3 = screen: triangle { $tri } on the model
lesson5-figures-footprint-4 = screen, zoomed: P = pixel ({ $px }, { $py }), y up
lesson5-figures-footprint-5 = chosen triangle
lesson5-figures-footprint-6 = { $tri } ({ $visible } visible pixels, the most of any triangle)
lesson5-figures-footprint-7 = v{ $k } uv → texel (5.1)
lesson5-figures-footprint-8 = { $v1 } → column { $v2 }, row { $v3 }
lesson5-figures-footprint-9 = P: pixel (x, y up)
lesson5-figures-footprint-10 = ({ $px }, { $py })
lesson5-figures-footprint-11 = P: perspective-correct uv → texel
lesson5-figures-footprint-12 = { $v1 } → column { $v2 }, row { $v3 }
lesson5-figures-footprint-13 = P: pixel colour = texel colour
lesson5-figures-footprint-14 = { $colour } = { $texel_colour }
lesson5-figures-footprint-15 = One triangle in uv space and on screen
lesson5-figures-footprint-16 = Top: the texture drawn in uv space, u to the right and v up, so uv (0, 0) is its bottom-left corner (5.2). The outlined triangle joins triangle { $tri }'s three vertex uvs: this patch of the texture is stretched over the triangle on the model (bottom). The zoomed panels label each vertex with its uv and texel (5.1). P is the triangle's pixel nearest its centroid: its perspective-correct uv { $v2 } falls in texel ({ $v3 }, { $v4 }) (pink), and the pixel shows that texel's colour { $colour }. Rendered unlit with nearest filtering so that pixel and texel match exactly.
lesson5-figures-texture-panel-1 = uv (0, 0)
lesson5-figures-texture-panel-2 = uv (1, 1)
lesson5-figures-texture-panel-3 = triangle's uvs
lesson5-figures-texture-zoom-1 = v{ $k }  uv ({ $v2 }, { $v3 })
lesson5-figures-texture-zoom-2 = texel ({ $v1 }, { $v2 })
# closeups.rs
lesson5-closeups-filters-1 = nearest: one texel per 7×7 block
lesson5-closeups-filters-2 = bilinear (5.3): ramps between centres
lesson5-closeups-filters-3 = |nearest − bilinear|
lesson5-closeups-filters-4 = difference, max over RGB
lesson5-closeups-filters-5 = Nearest against bilinear, texels larger than pixels
lesson5-closeups-filters-6 = A quad that fills a { $side }×{ $side } image shows texels { $i0 }–{ $v4 } × { $j0 }–{ $v6 } (columns × rows from the top) of the texture, the { $n }×{ $n } block with the most contrast, so each texel covers 7×7 pixels (magnification). Shown enlarged ×{ $SHOW_ZOOM } with the pixel grid. Nearest (5.1) repeats one texel per block, with hard steps at texel borders. Bilinear (5.3) blends the four texel centres around each pixel's uv: steps become ramps. Rings are texel centres, where s = t = 0 and bilinear returns the texel itself: the difference is { $v10 } there and up to { $v11 } on texel borders.
lesson5-closeups-filters-7 = close-up texels
lesson5-closeups-filters-8 = columns { $i0 }–{ $v2 }, rows { $j0 }–{ $v4 }
lesson5-closeups-filters-9 = pixels per texel
lesson5-closeups-filters-10 = max |nearest − bilinear| at texel centres
lesson5-closeups-filters-11 = max |nearest − bilinear| anywhere
lesson5-closeups-clamp-panel-1 = uv [0, 1]²
lesson5-closeups-clamp-panel-2 = a copy
lesson5-closeups-clamp-panel-3 = u < 0: the row
lesson5-closeups-clamp-panel-4 = above, its end
lesson5-closeups-clamp-panel-5 = u ≥ 1: the next
lesson5-closeups-clamp-panel-6 = row, its start
lesson5-closeups-clamp-panel-7 = v > 1: outside
lesson5-closeups-clamp-panel-8 = the image
lesson5-closeups-clamp-panel-9 = v < 0: outside the image
lesson5-closeups-clamp-panel-10 = magenta: an index outside the image
lesson5-closeups-clamp-panel-11 = (in C++: other memory, or a crash)
lesson5-closeups-clamp-panel-12 = column 0
lesson5-closeups-clamp-panel-13 = column { $lw }
lesson5-closeups-clamp-panel-14 = row 0, the top row
lesson5-closeups-clamp-panel-15 = row { $lh }, the bottom row
lesson5-closeups-clamp-panel-16 = texel (0, 0)
lesson5-closeups-clamp-panel-17 = texel ({ $lw }, 0)
lesson5-closeups-clamp-panel-18 = texel (0, { $lh })
lesson5-closeups-clamp-panel-19 = texel ({ $lw }, { $lh })
lesson5-closeups-clamp-1 = clamp to edge (5.1), tutor's lookup
lesson5-closeups-clamp-2 = repeat, for comparison only
lesson5-closeups-clamp-3 = the course's getColor: no clamp
lesson5-closeups-clamp-4 = uv outside [0, 1]: clamped by tutor, not by the course's getColor
lesson5-closeups-clamp-5 = A quad whose uv runs from −0.5 to 1.5 in both directions, nearest filtering; the dashed square is uv [0, 1]², the texture itself. Outside it, (5.1) clamps u and v to [0, 1] first, so every pixel left of the square reads column 0, every pixel above it row 0 and so on: the edge texels are smeared outward as stripes, and each corner shows a single texel. Without the clamp, u = −0.5 would ask for column { $v1 } and u = 1.5 for column { $v2 } of a { $width }-texel-wide texture: a read outside the image. The texture has 64 distinct texels and no border, so every stripe shows which texel it repeats. Middle, for comparison only: "repeat" (GL_REPEAT) would wrap uv instead and tile the texture. Right: the course framework's Texture::getColor, which does not clamp: it reads image_data.at(row, col) with col = u·W and row = (1 − v)·H truncated toward zero, and OpenCV's rows follow one another in memory, so a column past the right edge reads the start of the next row, a negative column the end of the row above, and a row outside the image memory that is not the texture's ({ $outside } pixels here, magenta). The read a student hits: Spot's uvs reach u = −0.052, which on its 1024-texel-wide texture is column { $v5 }, the end of the row above; its v = 1.00065 gives row −0.67, which truncation toward zero turns into row 0 and hides.
lesson5-closeups-clamp-6 = u = −0.5 → column
lesson5-closeups-clamp-7 = ⌊u·W⌋ = { $v1 } → clamped { $v2 }
lesson5-closeups-clamp-8 = u = 1.5 → column
lesson5-closeups-clamp-9 = ⌊u·W⌋ = { $v1 } → clamped { $v2 }
lesson5-closeups-clamp-10 = all pixels finite (no panic, no garbage)
lesson5-closeups-clamp-11 = course's getColor, pixels reading outside the image
lesson5-closeups-clamp-12 = course's getColor at Spot's u = −0.052, v = 0.5 (1024²)
lesson5-closeups-clamp-13 = column { $v1 }, row { $v2 }: flat index { $flat } = texel { $v4 }
lesson5-closeups-checker-panel-1 = blue at the TOP: v not flipped ✗
lesson5-closeups-checker-panel-2 = blue = uv (0, 0) at the bottom ✓
lesson5-closeups-checker-panel-3 = uv (0, 1)
lesson5-closeups-checker-panel-4 = uv (1, 1)
lesson5-closeups-checker-panel-5 = uv (1, 0)
lesson5-closeups-checker-panel-6 = uv (0, 0)
lesson5-closeups-v-flip-1 = row = ⌊(1 − v)·H⌋ (5.2) ✓
lesson5-closeups-v-flip-2 = row = ⌊v·H⌋, the flip forgotten ✗
lesson5-closeups-v-flip-3 = the model, with the flip ✓
lesson5-closeups-v-flip-4 = the model, without it ✗
lesson5-closeups-v-flip-5 = not found
lesson5-closeups-v-flip-6 = ({ $x }, { $y }) of { $side }×{ $side }, y up
lesson5-closeups-v-flip-7 = The v flip: v runs up, image rows run down
lesson5-closeups-v-flip-8 = Top: the checker (assets/checker.png) on a quad with uv (0, 0) at its bottom-left corner. The checker's blue square is stored in the image's bottom rows, where v is near 0. With (5.2), row = ⌊(1 − v)·H⌋, it lands at the bottom-left, where uv (0, 0) is. Without the flip (row = ⌊v·H⌋, written in this lesson for the illustration) uv (0, 0) reads the image's top row and the blue square moves to the top-left: the texture is upside down. Bottom: the same two lookups on the model with the lesson's texture (nearest, unlit); with the default uv_grid.png, green = v should brighten toward the top of the sphere, and without the flip it brightens toward the bottom.
lesson5-closeups-v-flip-9 = blue square centre with the flip
lesson5-closeups-v-flip-10 = blue square centre without the flip
# minify.rs
lesson5-minify-ground-1 = ground plane (built in the lesson)
lesson5-minify-figure-1 = dashed blue: D = { $from } in the centre column
lesson5-minify-figure-2 = nearest, level 0 (5.1): moiré far away
lesson5-minify-figure-3 = bilinear, level 0 (5.3): still moiré
lesson5-minify-figure-4 = trilinear mipmap (5.8): grey far away
lesson5-minify-figure-5 = level D (5.7)
lesson5-minify-figure-6 = the level D each pixel reads
lesson5-minify-figure-7 = { $name }, far band ×{ $CLOSEUP_ZOOM }
lesson5-minify-figure-8 = { $v1 } over { $v2 } pixels
lesson5-minify-figure-9 = Minification: nearest, bilinear and trilinear mipmapping
lesson5-minify-figure-10 = A { $CHECKER_TEXELS }×{ $CHECKER_TEXELS } checker with { $CHECK_TEXELS }-texel checks on a ground plane receding to the horizon, { $v4 }×{ $v5 } pixels. Near the camera a pixel covers less than a texel; far away it covers dozens, and one texel (nearest) or four (bilinear) stand for all of them: the checks alias into moiré. A mipmap keeps the texture at { $levels } levels, each texel the mean of 2×2 texels of the level below (5.5); each pixel reads level D = log2 L, L the longer side of its footprint in texels (5.6), (5.7), taken from how uv changes to the next pixel, blending the two levels around D (5.8). Above the dashed line D ≥ { $from }: a pixel spans { $v8 } texels, two checks, and level { $from } is a uniform 0.5. There the mean |c − 0.5| is { $v10 } (nearest), { $v11 } (bilinear) and { $v12 } (trilinear). D is { $v13 } at the bottom centre and { $v14 } just below the dashed line. Bottom row: columns { $x0 }–{ $v16 } and rows { $y0 }–{ $v18 } (y up) enlarged ×{ $CLOSEUP_ZOOM }.
lesson5-minify-figure-11 = mip levels
lesson5-minify-figure-12 = level D at the bottom centre pixel
lesson5-minify-figure-13 = level D at pixel ({ $v1 }, { $probe_y })
lesson5-minify-figure-14 = mean |c − 0.5| where D ≥ { $from }, nearest
lesson5-minify-figure-15 = mean |c − 0.5| where D ≥ { $from }, bilinear
lesson5-minify-figure-16 = mean |c − 0.5| where D ≥ { $from }, trilinear
# checks.rs
lesson5-checks-a_known_texel_has_its_colour-about = the centre of texel (2, 1) of a 4×3 texture reads that texel, nearest and bilinear
lesson5-checks-v_is_flipped_row_is_one_minus_v_times_h-about = (5.2) the row is ⌊(1 − v)·H⌋: v = 0.9 is near the top row, v = 0.1 near the bottom
lesson5-checks-uv_is_clamped_at_the_edges-about = (5.1) u, v ∈ {"{"}−0.05, 0, 1, 1.0007{"}"} read the edge texels, never index −1 or W
lesson5-checks-bilinear_weights_at_texel_centres_and_corners-about = (5.3) s = t = 0 at a texel centre (the texel itself), ½ at a texel corner (the mean of four)
lesson5-checks-bilinear_is_the_weighted_mean_of_four_texels-about = (5.3) at s = 0.25, t = 0.75 the colour is (1−s)(1−t)·c00 + s(1−t)·c10 + (1−s)t·c01 + st·c11
lesson5-checks-nearest_and_bilinear_agree_at_texel_centres-about = (5.1), (5.3) at all 35 texel centres of a 5×7 texture both filters return the texel
lesson5-checks-the_blue_texel_of_uv_0_0_lands_bottom_left_in_the_image-about = (5.2) through the whole pipeline: the bottom-left texel shows at the written image's bottom-left
lesson5-checks-the_render_reads_the_texture_at_perspective_correct_uv-about = each pixel of a tilted quad shows the texture at the uv where its view ray meets the quad
lesson5-checks-kd_from_the_texture_changes_only_the_diffuse_term-about = (5.4) changing the texel changes the colour by Δkd·Σ (I/r²)·max(0, n·l), nothing else
lesson5-checks-a-known-texel-has-its-colour-1 = 4×3 texture, grey except texel (column 2, row 1 from the top) = red; uv = (0.625, 0.5), its centre
lesson5-checks-a-known-texel-has-its-colour-2 = nearest = bilinear = (1.000, 0.000, 0.000)
lesson5-checks-a-known-texel-has-its-colour-3 = nearest = { $v1 }, bilinear = { $v2 }
lesson5-checks-a-known-texel-has-its-colour-4 = texels are stored row by row from the top, texel (i, j) at index j·W + i; a swapped W and H, a column-major index or a missing v flip reads another texel
lesson5-checks-v-is-flipped-row-is-one-minus-v-times-h-1 = 4×5 texture (H = 5), u = 0.3, v = 0.9, 0.7, 0.5, 0.1
lesson5-checks-v-is-flipped-row-is-one-minus-v-times-h-2 = rows ⌊(1 − v)·5⌋ = { $expected }, colours of texels (1, row)
lesson5-checks-v-is-flipped-row-is-one-minus-v-times-h-3 = rows { $rows }{ $v2 }
lesson5-checks-v-is-flipped-row-is-one-minus-v-times-h-4 = v not flipped: row = v·H instead of (1 − v)·H. v runs up the texture, image rows run down (5.2)
lesson5-checks-uv-is-clamped-at-the-edges-1 = uv ({ $u }, { $v }) → { $got }, want { $want }
lesson5-checks-uv-is-clamped-at-the-edges-2 = bilinear at uv ({ $u }, { $u }) = { $v3 }, want corner { $v4 }
lesson5-checks-uv-is-clamped-at-the-edges-3 = 4×3 texture, u and v each in {"{"}−0.05, 0, 1, 1.0007{"}"}: 16 nearest lookups and 4 bilinear ones
lesson5-checks-uv-is-clamped-at-the-edges-4 = columns 0, 0, 3, 3 and rows 2, 2, 0, 0, with those texels' colours
lesson5-checks-uv-is-clamped-at-the-edges-5 = all 20 as expected
lesson5-checks-uv-is-clamped-at-the-edges-6 = uv not clamped: index −1 or W. Clamp u and v to [0, 1] first, then the index to W − 1 and H − 1, because u = 1 gives ⌊1·W⌋ = W, one past the last column (5.1)
lesson5-checks-bilinear-weights-at-texel-centres-and-corners-1 = 4×4 texture; the centre of texel (1, 2), uv (0.375, 0.375); the corner of texels (1..2, 1..2), uv (0.5, 0.5)
lesson5-checks-bilinear-weights-at-texel-centres-and-corners-2 = centre: s = t = 0, colour { $v1 }; corner: block (1, 1), s = t = 0.5, colour { $v2 } (the mean)
lesson5-checks-bilinear-weights-at-texel-centres-and-corners-3 = centre: block ({ $i }, { $j }), s = { $s }, t = { $t }, colour { $v5 }; corner: block ({ $ci }, { $cj }), s = { $cs }, t = { $ct }, colour { $v10 }
lesson5-checks-bilinear-weights-at-texel-centres-and-corners-4 = bilinear without the −0.5: texel centres are at +0.5, so x = u·W − 0.5 and y = (1 − v)·H − 0.5 before taking ⌊x⌋, ⌊y⌋ and the weights (5.3)
lesson5-checks-bilinear-is-the-weighted-mean-of-four-texels-1 = 4×4 texture, uv (0.4375, 0.4375): x = 1.25, y = 1.75
lesson5-checks-bilinear-is-the-weighted-mean-of-four-texels-2 = the weights are swapped or t is measured upward: s grows toward column i + 1 (right), t toward row j + 1 (down the image), c = (1−s)(1−t)·c(i,j) + s(1−t)·c(i+1,j) + (1−s)t·c(i,j+1) + st·c(i+1,j+1) (5.3)
lesson5-checks-nearest-and-bilinear-agree-at-texel-centres-1 = 5×7 texture, uv at each of the 35 texel centres ((i + 0.5)/W, 1 − (j + 0.5)/H)
lesson5-checks-nearest-and-bilinear-agree-at-texel-centres-2 = bilinear without the −0.5 (texel centres are at +0.5), or nearest rounding instead of flooring: both filters must return the texel itself at its centre
lesson5-checks-nearest-and-bilinear-agree-at-texel-centres-3 = largest difference { $v1 }, at texel { $v2 }
lesson5-checks-the-blue-texel-of-uv-0-0-lands-bottom-left-in-the-image-1 = 8×8 texture, blue only in texel (0, 7), the image's bottom-left; a quad with uv (0, 0) at its bottom-left, 64×64 px
lesson5-checks-the-blue-texel-of-uv-0-0-lands-bottom-left-in-the-image-2 = the written image is blue at column 3, row 60 (bottom-left), grey at row 3 (top-left)
lesson5-checks-the-blue-texel-of-uv-0-0-lands-bottom-left-in-the-image-3 = bottom-left { $v1 }, top-left { $v2 }
lesson5-checks-the-blue-texel-of-uv-0-0-lands-bottom-left-in-the-image-4 = v not flipped (row = v·H instead of (1 − v)·H), or the framebuffer (y up) written to the image without its row flip: the texel of uv (0, 0) is stored in the image's bottom row (5.2)
lesson5-checks-the-render-reads-the-texture-at-perspective-correct-uv-1 = a quad tilted 62° away, 64×64 px, 16×16 texture with red = u, green = v; each covered pixel against the texture at the uv where the pixel's view ray meets the quad
lesson5-checks-the-render-reads-the-texture-at-perspective-correct-uv-2 = over 600 covered pixels, every colour within 0.002
lesson5-checks-the-render-reads-the-texture-at-perspective-correct-uv-3 = { $pixels } pixels, largest difference { $worst } at pixel { $at }
lesson5-checks-the-render-reads-the-texture-at-perspective-correct-uv-4 = uv interpolated with screen-space weights (naive): under perspective divide by w first, i.e. use the perspective-correct weights of lesson 3 (3.2); or the lookup flips v or offsets texels wrongly
lesson5-checks-kd-from-the-texture-changes-only-the-diffuse-term-1 = the lesson's shading at one point, kd = texel red (1, 0, 0) against kd = texel black (0, 0, 0)
lesson5-checks-kd-from-the-texture-changes-only-the-diffuse-term-2 = difference ({ $irradiance }, 0, 0), and the black texel still lit by ambient and specular
lesson5-checks-kd-from-the-texture-changes-only-the-diffuse-term-3 = difference ({ $x }, { $y }, { $z }), black texel gives ({ $x2 }, { $y2 }, { $z2 })
lesson5-checks-kd-from-the-texture-changes-only-the-diffuse-term-4 = the texture must replace kd only (5.4): multiplying the whole Blinn-Phong sum by the texel, or using it as ka or ks, darkens the highlight and the ambient term as well
# checks_mipmap.rs
lesson5-checks-mipmap-the_course_get_color_reads_the_next_row_or_outside_the_image-about = GAMES101's getColor does not clamp: on a 4×3 texture u = 1 reads the next row, v < 0 past the buffer
lesson5-checks-mipmap-each_mip_level_is_the_mean_of_two_by_two_texels-about = (5.5) level 1 of a 4×4 texture averages 2×2 texels, level 2 all 16; 1024² has 11 levels, 5×3 has 3
lesson5-checks-mipmap-a_quad_shrunk_four_times_reads_level_two-about = (5.6), (5.7) a 256² texture on a quad that fills 64×64 pixels: 4 texels a pixel, D = 2 everywhere
lesson5-checks-mipmap-trilinear_blends_the_two_levels_around_d-about = (5.8) at D = 1.25 the colour is 0.75·level 1 + 0.25·level 2: 0.75·0.1 + 0.25·0.5 = 0.2
lesson5-checks-mipmap-the_level_on_the_ground_plane_matches_the_ray_cast_footprint-about = (5.6), (5.7) D of the rendered ground plane equals log2 of the footprint found by ray casting
lesson5-checks-mipmap-trilinear_turns_the_far_checker_grey-about = (5.8) where a pixel spans two checks (D ≥ 3) trilinear reads 0.5; nearest still reads 0.15 or 0.85
lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-1 = uv ({ $x }, { $y }): course { $lands_on }, clamped { $ours }
lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-2 = past the buffer the figure shows { $past }, not magenta
lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-3 = 4×3 texture; uv (1, 0.5), (−0.3, 0.5), (−0.05, 0.5), (0.5, −0.2) read as the course's getColor does
lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-4 = course: texels (0, 2), (3, 0), (0, 1), outside; clamped (5.1): (3, 1), (0, 1), (0, 1), (2, 2)
lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-5 = all four as expected
lesson5-checks-mipmap-the-course-get-color-reads-the-next-row-or-outside-the-image-6 = the course's read is at<>(row, col) with col = u·W, row = (1 − v)·H truncated toward 0 and the flat index row·W + col; tutor clamps uv first (5.1)
lesson5-checks-mipmap-each-mip-level-is-the-mean-of-two-by-two-texels-1 = 4×4 texture, texel (i, j) = (0.25·i, 0.125·j, 0.5); and the level counts of 1024×1024 and 5×3
lesson5-checks-mipmap-each-mip-level-is-the-mean-of-two-by-two-texels-2 = level 1 texel (1, 0) = (0.625, 0.0625), level 2 = (0.375, 0.1875); 3, 11 and 3 levels
lesson5-checks-mipmap-each-mip-level-is-the-mean-of-two-by-two-texels-3 = level 1 texel (1, 0) = ({ $x }, { $y }), level 2 = ({ $x2 }, { $y2 }); { $v5 }, { $v6 } and { $v7 } levels
lesson5-checks-mipmap-each-mip-level-is-the-mean-of-two-by-two-texels-4 = (5.5) a texel of level k + 1 is the mean of texels (2i, 2j), (2i + 1, 2j), (2i, 2j + 1), (2i + 1, 2j + 1) of level k; the levels halve each side (rounded down) down to 1×1
lesson5-checks-mipmap-a-quad-shrunk-four-times-reads-level-two-1 = a 256×256 one-texel checker on a quad facing the camera that fills a 64×64 image
lesson5-checks-mipmap-a-quad-shrunk-four-times-reads-level-two-2 = D = log2(256/64) = 2 ± 0.01 at all 4096 pixels; colour 0.5 ± 0.001
lesson5-checks-mipmap-a-quad-shrunk-four-times-reads-level-two-3 = { $v1 } pixels, D from { $lo } to { $hi }, max |c − 0.5| = { $grey }
lesson5-checks-mipmap-a-quad-shrunk-four-times-reads-level-two-4 = (5.6) L is the footprint in level-0 texels: uv per pixel times (W, H); (5.7) D = log2 L
lesson5-checks-mipmap-trilinear-blends-the-two-levels-around-d-1 = 4×4 texture, columns 0–1 black, 2–3 white; uv (0.3, 0.5) at D = 1, 1.25, 2
lesson5-checks-mipmap-trilinear-blends-the-two-levels-around-d-2 = (5.8) blend bilinear on level ⌊D⌋ and ⌊D⌋ + 1 by t = D − ⌊D⌋: (1 − t)·lower + t·upper
lesson5-checks-mipmap-the-level-on-the-ground-plane-matches-the-ray-cast-footprint-1 = the ground plane of figure 6, { $v1 }×{ $v2 }, columns 13, 200, 371, every 7th row ({ $compared } pixels)
lesson5-checks-mipmap-the-level-on-the-ground-plane-matches-the-ray-cast-footprint-2 = |D − log2 L_exact| ≤ 0.02, L_exact from the uv where the rays through the pixel centre and its right and upper neighbours meet the plane
lesson5-checks-mipmap-the-level-on-the-ground-plane-matches-the-ray-cast-footprint-3 = max { $worst } at pixel { $worst_at }
lesson5-checks-mipmap-the-level-on-the-ground-plane-matches-the-ray-cast-footprint-4 = D comes from the uv difference to the next pixel right and up (5.6); the uv must be perspective-correct (lesson 3)
lesson5-checks-mipmap-trilinear-turns-the-far-checker-grey-1 = figure 6's plane, the { $n } pixels where D ≥ { $from } (a pixel spans { $v3 } texels, two checks)
lesson5-checks-mipmap-trilinear-turns-the-far-checker-grey-2 = mean |c − 0.5|: nearest { $half } (every texel is { $v2 } or { $v3 }), trilinear ≤ 0.001
lesson5-checks-mipmap-trilinear-turns-the-far-checker-grey-3 = nearest { $nearest }, trilinear { $trilinear }
lesson5-checks-mipmap-trilinear-turns-the-far-checker-grey-4 = (5.5) level 3 of a 4-texel checker is uniform 0.5; trilinear at D ≥ 3 must read levels ≥ 3 only (5.8)
# practice.rs
lesson5-practice-task-texel_index = (5.1), (5.2) the texel (column, row) that holds (u, v) on a W×H texture, row 0 at the top: u and v clamped to [0, 1], column floor(u·W), row floor((1 − v)·H), each at most W − 1, H − 1
lesson5-practice-start = Clamp first: let u = uv.x.clamp(0.0, 1.0), and the same for v. Then column = floor(u·W) and row = floor((1 − v)·H) — v grows upward, image rows grow downward (5.2). u = 1 gives column W, one past the last, so take the min with W − 1 (and with H − 1 for the row).
lesson5-practice-picture-caption = The lesson's model and texture in the course's scene, kd from the texel your texel_index picks.
lesson5-practice-v_is_flipped-about = (5.2) on an 8×4 texture, (0.3, 0.8) is texel (2, 0), (0.3, 0.1) is (2, 3) and (0.3, 0.5), on a texel boundary, is (2, 2): row = floor((1 − v)·H)
lesson5-practice-texel_centres_give_their_own_texel-about = (5.1) the centre ((i + ½)/W, 1 − (j + ½)/H) of every texel of an 8×4 and of a 3×5 texture gives (i, j)
lesson5-practice-uv_is_clamped_to_the_texture-about = (5.1) u, v ∈ {"{"}−0.05, 0, 1, 1.0007{"}"} give texels inside the 8×4 texture, those of the clamped uv
lesson5-practice-known_texels_of_the_uv_grid_have_their_colours-about = (5.1) uv (0.05, 0.05), (0.5, 0.5), (0.95, 0.95) on assets/uv_grid.png give the reference's texel colours
lesson5-practice-suspects-1 = v is not flipped: v runs bottom to top and image rows top to bottom, so row = floor((1 − v)·H) (5.2); with row = floor(v·H) the texture comes out upside down
lesson5-practice-suspects-2 = the row is H − 1 − floor(v·H): where v·H is a whole number (a texel boundary) that is the texel above the one that holds v; row = floor((1 − v)·H) (5.2)
lesson5-practice-suspects-3 = uv is not clamped: u = 1 (or v = 0) gives column W (row H), one past the last texel, and uv outside [0, 1] — which interpolation produces at silhouettes — goes further; clamp u and v to [0, 1] and the index to W − 1, H − 1 (5.1)
lesson5-practice-suspects-4 = the index is not capped: u and v are clamped, but u = 1 gives column W and v = 0 row H, one past the last texel — take the min with W − 1 and H − 1 (5.1)
lesson5-practice-suspects-5 = rounded instead of floor: texel i covers u·W ∈ [i, i + 1), so its index is floor(u·W), not round(u·W)
lesson5-practice-suspects-6 = scaled by W − 1: texel i covers u·W ∈ [i, i + 1), so multiply by W (and H) and clamp the index to W − 1
lesson5-practice-suspects-7 = shifted by half a texel: −½ belongs to bilinear lookup (texel centres at i + ½); nearest is floor(u·W)
lesson5-practice-suspects-8 = column and row are swapped: return (column, row) — u picks the column, v the row
lesson5-practice-suspects-9 = W and H are swapped: u spans the width W (the columns), v the height H (the rows)
lesson5-practice-hint-1 = { $actual } is outside the { $w }×{ $h } texture: columns run 0 … { $v4 } and rows 0 … { $v5 }; clamp u and v to [0, 1] and the index to W − 1, H − 1 (5.1)
lesson5-practice-hint-2 = column = floor(u·W), row = floor((1 − v)·H) after clamping u, v to [0, 1] (5.1), (5.2): here u·W = { $v1 } and (1 − v)·H = { $v2 }, so { $expected }
lesson5-practice-compare-1 = texel_index(uv = { $v1 }, { $w }, { $h })
lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-1 = the tutor's asset
lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-2 = reinstall the assets folder
lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-3 = { $DEFAULT_TEXTURE } ({ $w }×{ $h }) at uv { $v4 }
lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-4 = texel { $expected }, RGB ({ $x }, { $y }, { $z })
lesson5-practice-known-texels-of-the-uv-grid-have-their-colours-5 = texel { $actual }, RGB ({ $x }, { $y }, { $z })
lesson5-practice-picture-1 = lesson 5's texture lookup
# minify.rs
# single words drawn in the images
lesson5-label-corner = corner:
lesson5-label-zoomed = zoomed
lesson5-label-nearest = nearest
lesson5-label-bilinear = bilinear
lesson5-label-trilinear = trilinear
