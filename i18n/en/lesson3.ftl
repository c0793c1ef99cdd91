# Lesson 3: naive versus perspective-correct interpolation (lessons/lesson3_interpolation/).
lesson3-title = Naive versus perspective-correct interpolation
lesson3-in-one-line = Screen-space barycentrics are the wrong weights for a triangle seen in perspective; dividing by w makes them right.
lesson3-formula-3_1-meaning = Naive (screen-space) interpolation: the screen-space barycentrics applied to the vertex values. Right only when the three w are equal.
lesson3-formula-3_2-meaning = Perspective-correct interpolation: interpolate f/w and 1/w with the screen weights, then divide. wi is vertex i's clip-space w, its view-space depth −z_view: how far in front of the camera it lies along the view axis (not its distance from the eye).
lesson3-formula-3_3-meaning = The view depth at the pixel. It is 1 over the denominator of (3.2), so the corrected weights are Z·(α/w0, β/w1, γ/w2) and sum to one. Mind the pairing: the form Z = 1/(α/w[2] + β/w[1] + γ/w[0]) that circulates in students' notes on the assignment divides α by vertex 2's w; with w = (1, 2, 4) and (α, β, γ) = (0.5, 0.3, 0.2) it gives 2.105 instead of 1.429, and 4 instead of 1 at vertex 0.
lesson3-formula-3_4-meaning = zi is vertex i's NDC z. NDC z is A + B/w: already divided by w, and affine on screen like 1/w, so the plain screen weights interpolate it exactly; the depth test uses it.
lesson3-formula-3_5-meaning = Why (3.2) works: on a triangle seen in perspective, 1/w and f/w (for any f affine on the triangle) are affine in screen x and y, while f and w themselves are not. (3.6) shows it for 1/w; for f, write f = E·x + F·y + G·w + H on the plane and divide by w the same way.
lesson3-formula-3_6-meaning = The derivation of (3.5): the triangle lies in a plane, linear in clip x, y and w; dividing its equation by w leaves x/w = x_ndc and y/w = y_ndc, so 1/w is affine in NDC, and the viewport (1.6) keeps it affine on screen. The same as similar triangles: a point twice as far away moves half as much on screen.
lesson3-summary = The rasterizer finds screen-space barycentrics (α, β, γ) at each pixel centre (lesson 2). They are the right weights for the triangle on the screen, but not for the triangle in 3D: the perspective divide squashes the far part of a triangle, so equal steps on screen are unequal steps on the surface. Blending vertex attributes with the screen weights (3.1) bends textures at every triangle edge. The fix divides by w: 1/w and f/w are affine on screen (3.5), so interpolate those and divide (3.2); the same denominator gives the view depth Z (3.3). NDC z is the exception: it was divided by w already and is affine on screen, so the depth test uses the plain screen weights (3.4). (Derivation after Kok-Lim Low, "Perspective-Correct Interpolation", 2002, and the course forum's thread on Assignment 3's interpolation.) The lesson textures a checkerboard at a grazing angle both ways, measures both against the exact answer from a ray–plane intersection, and answers the course forum's question whether the view-space shading position needs the correction too.
lesson3-step-1 = Rasterize as in lesson 2: at each covered pixel centre, the screen-space (α, β, γ) from the edge functions. A trap in the course's framework: insideTriangle(int x, int y) is called with the integer pixel coordinates, so it tests the pixel's corner, not its centre (x + 0.5, y + 0.5); the picture then shifts by half a pixel and the barycentrics are those of the corner.
lesson3-step-2 = Keep 1/w of each vertex from the perspective divide (1.7). Do not throw w away after dividing: GAMES101's Triangle::toVector4() returns w = 1, which silently turns (3.2) into (3.1).
lesson3-step-3 = Depth-test with z_ndc interpolated by the screen weights (3.4).
lesson3-step-4 = Form (α/w0, β/w1, γ/w2); their sum is 1/Z (3.3).
lesson3-step-5 = The corrected weights are Z·(α/w0, β/w1, γ/w2) (3.2); they sum to one. Interpolate uv, normal, colour and the view-space position with them.
lesson3-step-6 = Check against the truth: cast the pixel centre's ray back through the inverse projection and view, intersect it with the plane, and compare uv and depth with the hit point.
lesson3-look-1 = Figure 1: the naive checker lines kink at the diagonal, where the two triangles meet, and the squares do not shrink with distance; the corrected lines run straight across the whole quad.
lesson3-look-2 = Figure 2: the naive error is zero at the four corners and largest along the diagonal, the edge from the nearest to the farthest corner.
lesson3-look-3 = Figure 3: along a row and a column, naive u is straight in each triangle and kinks at the diagonal; corrected u lies on the exact ray–plane dots, and bends with them along the column.
lesson3-look-4 = Figure 4: along the column, Z and u bend while 1/Z and u/Z are straight: that is why the correction divides by w (3.5), derived from the plane equation (3.6).
lesson3-look-5 = Figure 5: Z grows smoothly with distance and matches the ray–plane depth to float rounding; interpolating w itself naively is off by tens of per cent; z_ndc needs no correction and crowds toward +1.
lesson3-look-6 = Figure 6: on a finely tessellated model the two shadings differ by about one level of 255 at most, yet the naive shading point is off its pixel's ray.
lesson3-look-7 = Figure 7: on two big triangles the naive shading point is far off, and the pool of light on the quad lands in the wrong place.

# The run's key numbers (mod.rs)
lesson3-run-run-1 = the model
lesson3-run-run-2 = image size
lesson3-run-run-3 = covered pixels of the quad
lesson3-run-run-4 = { $v1 }×{ $v2 } texels
lesson3-run-run-5 = naive uv error, max (3.1)
lesson3-run-run-6 = { $v1 } uv = { $v2 } texels
lesson3-run-run-7 = naive uv error, mean (3.1)
lesson3-run-run-8 = { $v1 } uv = { $v2 } texels
lesson3-run-run-9 = corrected uv error vs ray–plane, max (3.2)
lesson3-run-run-10 = { $v1 } uv
lesson3-run-run-11 = view depth Z vs ray–plane, max relative (3.3)
lesson3-run-run-12 = naive α·w0+β·w1+γ·w2 as depth, max relative
lesson3-run-run-13 = z_ndc vs ray–plane, max (3.4)
lesson3-run-run-14 = corrected weights: max |sum − 1|
lesson3-run-run-15 = naive uv error with plane.obj's 512 triangles, max
lesson3-run-run-16 = { $v1 } uv
lesson3-run-run-17 = { $name } ({ $v2 } triangles)
lesson3-run-run-18 = --scene is lesson 2's input; lesson 3 renders its own plane and ignores it

# Figures (figures.rs, lines.rs): titles, captions, labels drawn in the images, numbers
lesson3-label-naive-uv = naive (3.1): α·uv0 + β·uv1 + γ·uv2
lesson3-label-corrected = perspective-correct (3.2)
lesson3-label-naive-plane-obj = naive, plane.obj (512 triangles)
lesson3-figure-checkers-title = The checkerboard at a grazing angle, naive and perspective-correct
lesson3-figure-checkers-caption = The same two triangles (dashed: their edges; dots: the corners with their clip w = −z_view, the depth in front of the camera) textured with uv interpolated by (3.1) and by (3.2). Naively each triangle is mapped affinely: the checker lines stay straight inside a triangle and kink where they cross the diagonal, and the squares do not shrink with distance. Divided by w, the lines run straight across both triangles. Right: naive interpolation on plane.obj's 512 small triangles: the kinks are still there, only smaller (the PlayStation's workaround). Worst naive error: { $two } uv with 2 triangles, { $many } uv with 512.
lesson3-number-naive-max-2 = naive max error (2 triangles)
lesson3-uv-texels = { $uv } uv = { $texels } texels
lesson3-number-naive-max-512 = naive max error (512 triangles)
lesson3-number-corrected-max = corrected max error
lesson3-uv = { $uv } uv
lesson3-label-worst-ring = ring: the worst pixel, { $uv } uv = { $texels } texels
lesson3-label-delta-uv = |Δuv| (uv)
lesson3-figure-error_map-title = How wrong the naive uv is
lesson3-figure-error_map-caption = |uv_naive − uv_correct| at every covered pixel, in uv units (the colour bar; 1 uv = { $texels } texels of the { $width }×{ $height } texture). The error is zero at the four corners, where both modes give the vertex values, and largest along the diagonal: that edge joins the nearest and the farthest corner (w = { $wmin } and { $wmax }, figure 1), and the naive weights run along it evenly in screen space. White: the triangles' edges; ring: the worst pixel. Mean { $mean } uv = { $meantexels } texels over { $covered } covered pixels.
lesson3-number-max-naive-correct = max |naive − correct|
lesson3-number-mean-naive = mean naive error
lesson3-label-z-view-units = Z (view units)
lesson3-label-z-formula = Z = 1/(α/w0 + β/w1 + γ/w2)  (3.3)
lesson3-label-relative-1e7 = relative × 1e-7
lesson3-label-z-error = |Z − Z_exact| / Z_exact (ray–plane)
lesson3-label-error-percent = error (%)
lesson3-label-naive-w-depth = α·w0 + β·w1 + γ·w2 as depth: error
lesson3-label-z-ndc = z_ndc with screen weights (3.4)
lesson3-figure-depth-title = Depth: view depth Z, naive w, and NDC z
lesson3-figure-depth-caption = Top left: the view depth Z (3.3) at each pixel, from { $zmin } to { $zmax } view units. Top right: its relative difference from the ray–plane distance along −z, at most { $zerror } — float rounding. Bottom left: interpolating w itself with the screen weights is wrong, by up to { $naive }%: w is not affine on screen, its reciprocal is. Bottom right: NDC z, interpolated with the plain screen weights (3.4), is exact (to { $ndc }): it was divided by w already and is affine on screen. It crowds toward +1 with distance, which is why depth-buffer precision falls off far away.
lesson3-number-z-range = Z range
lesson3-z-range-value = { $min } … { $max } view units
lesson3-number-z-error = max relative error of Z
lesson3-number-naive-w-error = max relative error of naive w
lesson3-number-z-ndc-error = max |z_ndc − exact|
lesson3-label-naive-p-view = naive p_view and normal (3.1)
lesson3-label-delta-colour = |Δ colour| (1/255)
lesson3-label-shading-difference = difference of the two shadings
lesson3-label-offset-px = offset (px)
lesson3-label-naive-offset = naive p_view: distance off its pixel
lesson3-number-max-delta-colour = max |Δ colour|
lesson3-of-255 = { $value } / 255
lesson3-number-mean-delta-colour = mean |Δ colour|
lesson3-number-max-delta-p-view = max |Δp_view|
lesson3-view-units = { $value } view units
lesson3-number-naive-off = naive p_view off its pixel (max)
lesson3-px = { $value } px
lesson3-number-corrected-off = corrected p_view off its pixel (max)
lesson3-figure-model-title = The forum's question on a model: interpolate the shading position how?
lesson3-figure-model-caption = The shader gets the view-space position (GAMES101's interpolated_shadingcoords) — must it be interpolated perspective-correctly too? Top: { $model } shaded with Blinn-Phong at the naive and at the corrected p_view and normal. Bottom left: their difference, at most { $max } and on average { $mean } of 255 — invisible, because its { $triangles } triangles are small, so the w of their corners hardly differ. Bottom right: the naive p_view projects back up to { $naive } px away from the pixel it shades (the corrected one { $corrected } px): it is not on the pixel's ray, so it is not the surface point seen there. Figure 7 asks the same of two big triangles.
lesson3-figure-quad_shading-title = The same question on two big triangles: the highlight moves
lesson3-figure-quad_shading-caption = The quad of figure 1 (dashed: its two triangles), untextured, lit by a point light just above it and shaded with Blinn-Phong at the naive and at the corrected p_view and normal. With corners at very different w, the naive shading point lies far from the surface point seen through the pixel (up to { $offset } px away on screen, bottom right), so the pool of light is drawn in the wrong place and stretched: up to { $max } of 255 apart. The answer to the forum's question: yes, interpolate p_view (like every attribute) with (3.2); the error is small on dense meshes and large on big triangles.
lesson3-label-axis-row = pixel x along row y = { $y }
lesson3-label-axis-column = pixel y along column x = { $x }
lesson3-label-naive-short = naive (3.1)
lesson3-label-exact = exact (ray–plane)
lesson3-label-diagonal = diagonal
lesson3-label-red-row-column = red: row y = { $y }, column x = { $x }
lesson3-label-red-lines = red: the row and the column
lesson3-label-u-row = u along the row
lesson3-label-u-column = u along the column
lesson3-figure-scanlines-title = u along a row and a column: naive, corrected and exact
lesson3-figure-scanlines-caption = Left: a row and a column of pixels (red) through the quad; yellow rings mark where they cross the diagonal. Middle and right: u at each pixel centre of the line. The exact value (white dots) comes from casting the pixel centre's ray back through the inverse projection and view and intersecting it with the plane. Naive u (3.1) is straight within each triangle and kinks at the diagonal. Along the row the plane's depth is constant (the camera does not roll), so the exact u is a straight line there too — the naive one is still wrong, because its weights come from corners at other depths. Along the column depth changes and the exact u bends; corrected u (3.2) follows it. Naive is off by up to { $row } uv ({ $rowtexels } texels) on the row and { $column } uv ({ $columntexels } texels) on the column; corrected by { $corrected } uv.
lesson3-number-naive-row = max naive error on the row
lesson3-number-naive-column = max naive error on the column
lesson3-number-corrected-both = max corrected error on both
lesson3-figure-why-title-short = Why dividing by w works
lesson3-figure-why-empty = The column has no covered pixels at this size.
lesson3-label-chord = straight line through the ends
lesson3-label-naive-w = α·w0 + β·w1 + γ·w2 (naive)
lesson3-label-inv-z-units = 1/Z (1 / view units)
lesson3-label-exact-u = exact u (ray–plane)
lesson3-label-u-over-z-units = u/Z (1 / view units)
lesson3-label-exact-u-over-z = exact u/Z (ray–plane)
lesson3-label-z-curved = Z along the column: curved
lesson3-label-inv-z-straight = 1/Z along the column: straight
lesson3-label-u-curved = u along the column: curved
lesson3-label-u-over-z-straight = u/Z along the column: straight
lesson3-figure-why-title = Why dividing by w works: 1/w is affine on screen
lesson3-figure-why-caption = Along the column of figure 3 (where the depth changes). Left: the view depth Z is not affine in screen y — it sags below the straight line through its ends by up to { $z } of its range — so no screen-space weights can interpolate it; interpolating the corners' w naively (orange) is far off and kinks at the diagonal. Top right: 1/Z lies on its straight line (to { $inv }). Bottom: u bends away from its chord ({ $u }) while u/Z lies on its own ({ $uoverz }). That is (3.5): interpolate 1/w and u/w with the screen weights and divide, u = (u/w)/(1/w), which is (3.2); Z is the reciprocal of the first (3.3).
lesson3-number-bend-z = bend of Z (share of its range)
lesson3-number-bend-inv-z = bend of 1/Z
lesson3-number-bend-u = bend of u
lesson3-number-bend-u-over-z = bend of u/Z

# Checkpoints (checks.rs): what each pins down, inputs, expected values, hints
lesson3-check-one_over_w_from_the_plane_equation_equals_the_interpolated_one-about = (3.6) on each triangle of the quad, (A·x_ndc + B·y_ndc + C)/D equals α/w0 + β/w1 + γ/w2 (3.5) at 4 screen points, relative 1e-6
lesson3-check-the_swapped_depth_formula_pairs_alpha_with_the_wrong_vertex-about = w = (1, 2, 4), (α, β, γ) = (0.5, 0.3, 0.2): Z = 1/0.7 = 1.428571 (3.3); 1/(α/w2 + β/w1 + γ/w0) = 1/0.475 = 2.105263; at α = 1 it gives w2 = 4, not w0 = 1
lesson3-check-perspective_correct_uv_matches_the_ray_plane_value-about = (3.2) uv at every covered pixel equals the exact uv of the ray–plane hit, to 1e-4
lesson3-check-naive_uv_is_off_on_the_grazing_plane-about = (3.1) the screen weights put uv more than 0.2 off somewhere on the grazing quad
lesson3-check-interpolated_depth_matches_the_exact_view_depth-about = (3.3) Z = 1/(α/w0+β/w1+γ/w2) equals the ray–plane distance along −z, relative 1e-4
lesson3-check-ndc_depth_with_screen_weights_is_exact-about = (3.4) the depth-tested z_ndc equals the hit point's NDC z, to 1e-5
lesson3-check-both_modes_agree_under_an_orthographic_camera-about = every w is 1 under an orthographic camera, so (3.1) = (3.2) = the exact uv
lesson3-check-corrected_weights_sum_to_one-about = the weights (3.2) used at every pixel sum to 1, to 1e-5
lesson3-check-at_the_vertices_both_modes_give_the_vertex_values-about = with (α, β, γ) = (1, 0, 0) etc. both modes return the vertex's own attributes
lesson3-check-draw_interpolates_with_the_mode_it_is_given-about = draw's Naive gives (3.1) and its PerspectiveCorrect gives (3.2) at every pixel
lesson3-check-one_over_w_is_affine_on_screen_but_w_is_not-about = (3.5) along a column, exact 1/Z lies on a straight line (1e-9) and Z bends off it by > 5%
lesson3-check-corrected_view_position_lies_on_the_pixel_ray-about = on the torus, the corrected p_view projects back into its pixel centre (< 0.01 px)
lesson3-check-input-1 = the 6×6 ground quad (2 triangles) at a grazing angle, { $width }×{ $height }, all { $covered } covered pixels
lesson3-check-uv-hint-1 = the uv is neither (3.2) nor a known mistake: check perspective_weights (varyings.rs) and that prepare keeps inv_w = 1/w of each vertex (src/raster/clip.rs)
lesson3-check-uv-hint-2 = it equals the naive value (3.1): w was forced to 1 (the course's toVector4() trap: Vector4f(x, y, z, 1) drops w) or the screen weights were used
lesson3-check-uv-hint-3 = it matches weights α/z_ndc: divided by z_ndc instead of w (w is the clip w, the view distance; NDC z is already divided)
lesson3-check-uv-hint-4 = it matches α·f0/w0 + β·f1/w1 + γ·f2/w2 alone: forgot to divide by the sum of the weights α/w0 + β/w1 + γ/w2 (i.e. to multiply by Z, (3.3))
lesson3-check-uv-hint-5 = it matches weights α·w: multiplied by w instead of dividing (pass 1/w, the reciprocal, into the weights)
lesson3-check-uv-hint-6 = at pixel ({ $v1 }, { $v2 }) { $hint }
lesson3-check-perspective-correct-uv-matches-the-ray-plane-value-1 = max |uv − uv_exact| ≤ { $UV_TOL }
lesson3-check-perspective-correct-uv-matches-the-ray-plane-value-2 = max { $drawn_max } uv at pixel { $drawn_worst }
lesson3-check-naive-uv-is-off-on-the-grazing-plane-1 = the Naive mode matches the exact uv, so it is dividing by w: check that draw uses the screen weights bary_screen for Interpolation::Naive (src/raster/draw.rs)
lesson3-check-naive-uv-is-off-on-the-grazing-plane-2 = the naive error is smaller than expected: is the camera perspective, and is the quad still two big triangles?
lesson3-check-naive-uv-is-off-on-the-grazing-plane-3 = max |uv_naive − uv_exact| > { $NAIVE_MARGIN }
lesson3-check-naive-uv-is-off-on-the-grazing-plane-4 = max { $drawn_max } uv at pixel { $drawn_worst } (mean { $naive_mean })
lesson3-check-interpolated-depth-matches-the-exact-view-depth-1 = Z must be 1/(α/w0 + β/w1 + γ/w2) (3.3): check perspective_weights (varyings.rs)
lesson3-check-interpolated-depth-matches-the-exact-view-depth-2 = Z is 1: every w was forced to 1 (the course's toVector4() trap: Vector4f(x, y, z, 1) drops w); keep 1/w of each vertex from the divide
lesson3-check-interpolated-depth-matches-the-exact-view-depth-3 = Z equals α·w0 + β·w1 + γ·w2: w was interpolated with the screen weights; interpolate 1/w and take the reciprocal (3.3)
lesson3-check-interpolated-depth-matches-the-exact-view-depth-4 = Z matches 1/(α/z0 + β/z1 + γ/z2) with NDC z: divided by z_ndc instead of w (3.3)
lesson3-check-interpolated-depth-matches-the-exact-view-depth-5 = Z equals α/w0 + β/w1 + γ/w2: forgot the reciprocal, Z = 1/(α/w0 + β/w1 + γ/w2) (3.3)
lesson3-check-interpolated-depth-matches-the-exact-view-depth-6 = max |Z − Z_exact| / Z_exact ≤ { $DEPTH_TOL }
lesson3-check-interpolated-depth-matches-the-exact-view-depth-7 = max { $depth_max_rel } at pixel { $depth_worst }
lesson3-check-ndc-depth-with-screen-weights-is-exact-1 = z_ndc must be α·z0 + β·z1 + γ·z2 with the screen weights and NDC z of the vertices (3.4): check draw_with (src/raster/draw.rs)
lesson3-check-ndc-depth-with-screen-weights-is-exact-2 = z_ndc was perspective-corrected: NDC z is already divided by w and affine on screen, so it takes the plain screen weights (3.4)
lesson3-check-ndc-depth-with-screen-weights-is-exact-3 = the depth buffer holds the view depth Z, not z_ndc (3.4)
lesson3-check-ndc-depth-with-screen-weights-is-exact-4 = max |z_ndc − z_ndc_exact| ≤ 1e-5
lesson3-check-ndc-depth-with-screen-weights-is-exact-5 = max { $z_ndc_max } at pixel { $z_ndc_worst }
lesson3-check-both-modes-agree-under-an-orthographic-camera-1 = the quad under an orthographic camera, { $w }×{ $h }, all { $covered } covered pixels
lesson3-check-both-modes-agree-under-an-orthographic-camera-2 = max |uv_naive − uv_correct| ≤ 1e-5, both within 1e-4 of the exact uv
lesson3-check-both-modes-agree-under-an-orthographic-camera-3 = |naive − correct| { $naive_vs_correct_max }, correct vs exact { $drawn_max }, naive vs exact { $naive_max }
lesson3-check-both-modes-agree-under-an-orthographic-camera-4 = with every w = 1, (3.2) is (3.1): a difference means the corrected weights are not normalized by their sum, or w is not the clip w (is it taken from z?)
lesson3-check-corrected-weights-sum-to-one-1 = max |Σ weights − 1| ≤ 1e-5
lesson3-check-corrected-weights-sum-to-one-2 = max { $weight_sum_max }
lesson3-check-corrected-weights-sum-to-one-3 = the weights Z·(α/w0, β/w1, γ/w2) sum to one only when divided by their sum: forgot to divide by α/w0 + β/w1 + γ/w2 (3.2)
lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-1 = { $mode } at vertex { $i }
lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-2 = the quad's two triangles, (α, β, γ) = (1, 0, 0), (0, 1, 0), (0, 0, 1), both modes
lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-3 = uv and p_view equal the vertex's, to 1e-5
lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-4 = largest difference { $v1 } ({ $v2 })
lesson3-check-at-the-vertices-both-modes-give-the-vertex-values-5 = at a vertex the corrected weights are (1/w0, 0, 0)·w0 = (1, 0, 0): a different value means the weights are not divided by their sum, or 1/w belongs to another vertex (order of inv_w)
lesson3-check-draw-interpolates-with-the-mode-it-is-given-1 = the grazing quad drawn with each mode; Fragment::varyings against Fragment::interpolate(mode)
lesson3-check-draw-interpolates-with-the-mode-it-is-given-2 = equal to 1e-6
lesson3-check-draw-interpolates-with-the-mode-it-is-given-3 = largest difference { $v1 } (mode { $v2 })
lesson3-check-draw-interpolates-with-the-mode-it-is-given-4 = draw picks its weights by the mode in draw_with (src/raster/draw.rs): are Naive and PerspectiveCorrect swapped, or one mode always used?
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-1 = column x = { $x }
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-2 = covered pixels
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-3 = fewer than 3
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-4 = the quad covers too few pixels in this column: is the camera still the lesson's?
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-5 = the exact view depth at the { $v1 } covered pixel centres of column x = { $x }
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-6 = 1/Z off the straight line through its ends ≤ 1e-9 of its range, Z off it by > 0.05
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-7 = 1/Z { $inv }, Z { $z }
lesson3-check-one-over-w-is-affine-on-screen-but-w-is-not-8 = the ray–plane values come from the inverse of clip_from_view: is the projection's w row (0, 0, −1, 0), so that w = −z_view (transform.rs, (1.4))?
lesson3-check-corrected-view-position-lies-on-the-pixel-ray-1 = a model
lesson3-check-corrected-view-position-lies-on-the-pixel-ray-2 = the tutor's assets are missing: set TUTOR_ASSETS or run from the source tree
lesson3-check-corrected-view-position-lies-on-the-pixel-ray-3 = the corrected p_view is the naive one: w was forced to 1 (the course's toVector4() trap) or the screen weights were used (3.1)
lesson3-check-corrected-view-position-lies-on-the-pixel-ray-4 = p_view must be interpolated with the corrected weights (3.2): a shading point off the pixel's ray means its weights are not Z·(α/w0, β/w1, γ/w2), e.g. not divided by their sum
lesson3-check-corrected-view-position-lies-on-the-pixel-ray-5 = assets/torus.obj at { $w }×{ $h }, { $v3 } covered pixels: p_view projected with clip_from_view and the viewport
lesson3-check-corrected-view-position-lies-on-the-pixel-ray-6 = corrected p_view within 0.01 px of its pixel centre
lesson3-check-corrected-view-position-lies-on-the-pixel-ray-7 = corrected { $correct } px, naive { $naive } px
lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-1 = ({ $x }, { $y }): { $from_plane } vs { $interpolated }
lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-2 = the grazing quad's two triangles, at the screen points with weights (⅓, ⅓, ⅓), (0.7, 0.2, 0.1), (0.1, 0.1, 0.8), (0.25, 0.6, 0.15)
lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-3 = 1/w from the plane A·x + B·y + C·w = D through the clip-space corners, (A·x_ndc + B·y_ndc + C)/D, equal to α/w0 + β/w1 + γ/w2, relative 1e-6
lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-4 = worst relative difference { $worst }; { $v2 }
lesson3-check-one-over-w-from-the-plane-equation-equals-the-interpolated-one-5 = (3.6) divide the plane equation by w: A·x/w + B·y/w + C = D/w; x/w and y/w are the NDC coordinates, so 1/w is affine on screen
lesson3-check-the-swapped-depth-formula-pairs-alpha-with-the-wrong-vertex-1 = w = (1, 2, 4) at vertices 0, 1, 2; (α, β, γ) = (0.5, 0.3, 0.2), and the vertex 0 itself (1, 0, 0)
lesson3-check-the-swapped-depth-formula-pairs-alpha-with-the-wrong-vertex-2 = (3.3): 1/(0.5/1 + 0.3/2 + 0.2/4) = 1/0.7 = 1.428571 and 1 at vertex 0; swapped: 1/(0.5/4 + 0.3/2 + 0.2/1) = 1/0.475 = 2.105263 and 4 at vertex 0
lesson3-check-the-swapped-depth-formula-pairs-alpha-with-the-wrong-vertex-3 = (3.3) { $z }, at vertex 0 { $z_vertex }; swapped { $v3 }, at vertex 0 { $swapped_vertex }
lesson3-check-the-swapped-depth-formula-pairs-alpha-with-the-wrong-vertex-4 = α belongs to vertex 0, so it divides by w0: Z = 1/(α/w0 + β/w1 + γ/w2); the swapped form agrees only where w0 = w2

# The exercise (practice.rs)
lesson3-practice-task-perspective_weights = (3.2) the perspective-correct weights from the screen weights (α, β, γ) and the three vertices' clip w: (α/w0, β/w1, γ/w2), divided by their sum
lesson3-practice-start = Each weight is the screen weight divided by its vertex's w: q = (α/w0, β/w1, γ/w2). Those are proportional to the right weights but do not sum to 1; divide q by q.x + q.y + q.z (that sum is 1/Z, (3.3)). Vec3 divides component-wise: `bary_screen / w`.
lesson3-practice-picture-caption = The grazing checkerboard quad of the lesson, its uv interpolated with perspective_weights.
lesson3-practice-weights_match_hand_computed_values-about = (3.2) α, β, γ = (0.2, 0.3, 0.5) with w = (1, 2, 4) give (0.421053, 0.315789, 0.263158)
lesson3-practice-weights_sum_to_one-about = (3.3) the weights sum to 1 for any w, to 1e-5
lesson3-practice-equal_w_leaves_the_screen_weights-about = with w0 = w1 = w2 there is no perspective: the weights are α, β, γ
lesson3-practice-grazing_quad_uv_matches_the_ray_plane_value-about = uv from your weights equals the exact ray–plane uv at every pixel of the lesson's quad, to 1e-4
lesson3-practice-suspects-1 = these are the screen weights (3.1): w was forced to 1 — the course framework's toVector4() trap, Vector4f(x, y, z, 1.0), drops the real w — or w was not used at all; divide each weight by its vertex's w
lesson3-practice-suspects-2 = α/w0, β/w1, γ/w2 are right up to a factor: divide them by their sum α/w0 + β/w1 + γ/w2 (i.e. multiply by Z, (3.3)) so they sum to 1
lesson3-practice-suspects-3 = multiplied by w instead of dividing: the weights are α/w0, β/w1, γ/w2 (1/w is affine on screen, w is not, (3.5))
lesson3-practice-suspects-4 = multiplied by w instead of dividing, and not normalized: use α/wi, then divide by the sum
lesson3-practice-suspects-5 = divided by w twice: the screen weights already went through one divide by w (the projection); divide by w once more, not twice
lesson3-practice-suspects-6 = divided by the sum of the w's: the sum to divide by is that of the quotients, α/w0 + β/w1 + γ/w2 (it is 1/Z, (3.3))
lesson3-practice-suspects-7 = Z was interpolated linearly, as α·w0 + β·w1 + γ·w2: on screen 1/w is affine, not w, so Z = 1/(α/w0 + β/w1 + γ/w2) (3.3), (3.5)
lesson3-practice-hint-1 = the weights are neither (3.2) nor a known mistake: here q = bary_screen / w = { $q }, their sum { $sum }, and q over that sum is { $normalized }
lesson3-practice-compare-with-1 = perspective_weights(bary_screen = { $v1 }, w = { $v2 })
lesson3-practice-weights-sum-to-one-1 = weights summing to 1 ± 1e-5: { $expected }
lesson3-practice-weights-sum-to-one-2 = { $actual } (sum { $sum })
lesson3-practice-grazing-quad-uv-matches-the-ray-plane-value-1 = largest |uv − uv_exact| { $err } at pixel ({ $x }, { $y }): uv ({ $x2 }, { $y2 }) against ({ $x3 }, { $y3 })
lesson3-practice-grazing-quad-uv-matches-the-ray-plane-value-2 = at that pixel (α, β, γ) = { $v1 }, w = { $v2 }: { $v3 }
lesson3-practice-grazing-quad-uv-matches-the-ray-plane-value-3 = the lesson's grazing quad at { $width }×{ $height }, { $covered } covered pixels, uv = weighted vertex uvs
lesson3-practice-grazing-quad-uv-matches-the-ray-plane-value-4 = max |uv − uv_exact| ≤ 1e-4
