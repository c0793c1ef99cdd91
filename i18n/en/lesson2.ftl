lesson2-title = The inside test and barycentric coordinates
lesson2-formula-2_1-meaning = The edge function: positive when p is left of the edge a → b (screen y up), zero on its line, negative right of it; its size is twice the area of the triangle (a, b, p).
lesson2-formula-2_2-meaning = The barycentric coordinates: each edge function over its value at the opposite vertex, which is the same for all three, twice the signed area; all three are ≥ 0 exactly when p is inside.
lesson2-formula-2_3-meaning = The top-left rule: a top edge is horizontal with the triangle below it, a left edge has the triangle on its right; an edge shared by two triangles is top or left for exactly one of them.
lesson2-formula-2_4-meaning = The barycentrics are weights: mixing the vertices with them rebuilds the point, and mixing depths or colours with them interpolates those (lesson 3).
lesson2-formula-2_5-meaning = The bounding box: only pixels whose centre x + ½ can lie in the triangle are tested, and never one outside the W×H image.
lesson2-formula-2_6-meaning = The depth buffer holds, per pixel, the NDC z of the nearest fragment so far; cleared to +∞, so the first fragment at a pixel always passes.
lesson2-formula-2_7-meaning = The depth test, the stage depth_test: compare the fragment's z with the stored one and replace it only when nearer (smaller); a tie keeps the earlier fragment. The order of the triangles no longer matters.
lesson2-formula-2_8-meaning = What the buffer holds: the third row of the projection (1.5) over w. It is a hyperbola in the view depth d — −1 at the near plane, +1 at the far one, and most of the range spent just behind near — and affine on screen, which is why (3.4) interpolates it with the screen weights.
lesson2-formula-2_9-meaning = The depth difference one step Δz of the stored z spans at depth d, from the slope of (2.8): it grows as d² and as 1/n. Two surfaces closer than that get the same z and the test picks between them at random: z-fighting.
lesson2-formula-2_10-meaning = The winding on screen is the sign of the doubled area, the denominator of (2.2). A closed mesh listed counter-clockwise from outside shows its back faces clockwise; culling them halves the work before the scan, but does not replace the depth test.
lesson2-formula-2_11-meaning = Before the divide, the clipper cuts each triangle where it crosses the near plane z = −w; the attributes are cut at the same t. Dividing first is wrong: a corner behind the eye has w < 0, and x/w, y/w flip it to the other side of the image.
lesson2-summary = A pixel is covered when its centre (i + ½, j + ½) lies inside the triangle. Three edge functions (2.1) say on which side of each edge the centre is; divided by the doubled area they are the barycentric coordinates (α, β, γ) (2.2), the weights that rebuild the point from the vertices (2.4) and later interpolate depth and attributes. A centre exactly on an edge goes to one triangle only, by the top-left rule (2.3), so a mesh has no gaps and no double hits. Only the pixels in the triangle's bounding box, clamped to the image, are tested (2.5). Where triangles overlap, the depth buffer decides: cleared to +∞ (2.6), it keeps per pixel the NDC z of the nearest fragment so far, and a new fragment replaces it only when nearer (2.7) — the depth_test stage — so the order of the triangles does not matter, which no sorting can achieve for triangles that overlap in a cycle (the painter's algorithm). What it stores, NDC z, is a hyperbola in the view depth (2.8): precise near the camera, coarse far away (2.9), where surfaces a hair apart fight. Triangles facing away can be dropped first by their winding on screen (2.10). Before the divide by w, triangles are clipped in clip space where they cross the near plane (2.11), so a corner behind the eye never flips to the other side.
lesson2-step-1 = Take the triangle's screen vertices a, b, c (pixels, y up) from `prepare`: near clip, divide by w, viewport (lesson 1).
lesson2-step-2 = Compute the bounding box of a, b, c, shrink it to the pixel centres inside it and clamp it to the image (2.5).
lesson2-step-3 = For each pixel of the box, bottom row first, evaluate the three edge functions at its centre (2.1).
lesson2-step-4 = Flip their signs if the triangle is clockwise, so inside is positive for both windings; the centre is covered when all three are > 0, or one is exactly 0 on a top or left edge (2.3). Screen y is up, and a top edge (triangle below it) is the same edge that is on top in the written image.
lesson2-step-5 = Divide the edge functions by the doubled area to get α, β, γ (2.2); they sum to 1 and rebuild the centre (2.4). The depth test and the shader use them next.
lesson2-step-6 = Before the first triangle, clear the depth buffer to +∞ and the colour buffer to the background (2.6).
lesson2-step-7 = For each covered pixel, interpolate the fragment's NDC z with the screen weights (3.4) and compare it with the stored z: when smaller, store it and the fragment's colour; otherwise drop the fragment (2.7).
lesson2-step-8 = Before any of this, `prepare` clips each triangle in clip space where it crosses the near plane z + w = 0 (2.11); only then does it divide by w, which is positive for every corner that is left.
lesson2-step-9 = With Cull::Back, drop a triangle whose screen winding is clockwise, E_ab(c) < 0, before its scan (2.10); the depth test is still needed where front faces overlap.
lesson2-step-10 = Mind the precision: z_ndc (2.8) crowds toward +1, one f32 step of it spans a depth that grows as d²/n (2.9); keep near as far out as the scene allows.
lesson2-look-1 = Figure 1: a pixel is filled exactly when its centre dot is inside the yellow edges; how much of the square the triangle covers does not matter.
lesson2-look-2 = Figure 1: inside, α, β, γ are all ≥ 0; on the pixels outside, one is negative, the one whose edge the centre is beyond.
lesson2-look-3 = Figure 2: each vertex is pure red, green or blue (α, β or γ = 1); the colour fades linearly to the opposite edge, where that coordinate is 0.
lesson2-look-4 = Figure 3: every centre ringed on the shared edge has the colour of one triangle, the one for which the edge is a left (or top) edge.
lesson2-look-5 = Figure 4: with the top-left rule the count is 1 everywhere inside, no red and no ringed hole; the naive ≥ 0 test hits the shared edge twice, the naive > 0 test leaves it empty.
lesson2-look-6 = Figure 5: the scan visits every pixel of the box; the signs of E_bc, E_ca, E_ab flip as the centre crosses each edge, and a pixel is covered only when all three are > 0.
lesson2-look-7 = lesson2_painter.png: each triangle lies over the next at one corner; whatever order the painter draws them in, the last one covers a corner it should not. The depth test gets all six orders right.
lesson2-look-8 = lesson2_zbuffer.png: the buffer starts at +∞ (slate); T0 passes everywhere; T1 and T2 are rejected (red) exactly where an earlier, nearer triangle lies over them.
lesson2-look-9 = lesson2_depth_buffer.png: over the whole range [−1, 1] the model is one colour — its depths are squeezed near +1 — and only over its own range does the shape appear.
lesson2-look-10 = lesson2_z_precision.png: z_ndc shoots up right behind the near plane; the depth one f32 step resolves grows as d²; the wall shows through the poster only far away, and not at all with near = 1.
lesson2-look-11 = lesson2_clipping.png: the green quadrilateral a, b, q, p ends exactly on the near plane; the triangle divided first lies entirely below a–b, where the real one has nothing.
lesson2-look-12 = lesson2_culling.png: without a depth test the back faces (red) cover the front ones; culling removes them, yet the inner ring still overlaps wrongly until the depth test is on.

# mod.rs
lesson2-mod-run-1 = { $width } × { $height } pixels
lesson2-mod-run-2 = triangles in the file
lesson2-mod-run-3 = pieces drawn (after near clipping)
lesson2-mod-run-4 = triangles skipped
lesson2-mod-run-5 = the model
lesson2-mod-grid-scene-1 = the lesson's triangle
lesson2-mod-shared-edge-scene-1 = the lesson's two triangles
lesson2-error-size-too-large = --size { $w }x{ $h } is too large for lesson 2's pixel-level figures; use at most 2048x2048 pixels
lesson2-error-scene-too-large = { $path }: { $width }x{ $height } is too large for lesson 2's pixel-level figures; use at most 2048x2048 pixels, or draw it smaller with --size
lesson2-number-scene = scene
lesson2-number-image = image
# checkpoints.rs
lesson2-checkpoints-centroid_barycentrics_are_one_third-about = (2.2) at the centroid α = β = γ = ⅓, for both windings
lesson2-checkpoints-barycentrics_sum_to_one-about = (2.2) α + β + γ = 1 inside and outside
lesson2-checkpoints-point_is_rebuilt_from_barycentrics-about = (2.4) α·a + β·b + γ·c gives p back
lesson2-checkpoints-top_left_rule_owns_top_and_left_edges-about = (2.3) centres on top and left edges are in, bottom and right out, in the written image
lesson2-checkpoints-centre_on_an_edge_is_covered_by_exactly_one_triangle-about = (2.3) the 12 centres on figure 3's shared edge are hit once
lesson2-checkpoints-centres_on_vertices_are_covered_once-about = (2.3) a centre on a vertex shared by a fan or a grid is hit once
lesson2-checkpoints-jittered_triangulated_grid_has_no_gaps_and_no_double_hits-about = (2.3) a jittered mesh tiles the pixels exactly
lesson2-checkpoints-sliver_triangles_are_not_lost_or_doubled-about = (2.3) 1000 thin triangles of a fan and 400 of a strip still tile
lesson2-checkpoints-degenerate_triangles_cover_nothing-about = zero-area triangles are skipped and light no pixel
lesson2-checkpoints-bounding_box_is_clamped_to_the_image-about = (2.5) the scanned box never leaves the image
lesson2-checkpoints-depth_buffer_starts_at_infinity_and_keeps_the_nearest-about = (2.6), (2.7) cleared to +∞; afterwards +∞ where nothing drew, the nearer z at each overlap
lesson2-checkpoints-cyclic_triangles_are_drawn_correctly_in_every_submission_order-about = (2.7) three triangles overlapping in a cycle: the same right picture in all 6 orders
lesson2-checkpoints-painters_algorithm_fails_on_the_cyclic_overlap_in_every_order-about = without a depth test every order gets a corner of the cycle wrong
lesson2-checkpoints-ndc_z_of_known_view_depths_follows_the_hyperbola-about = (2.8) near 0.1, far 50: d = 0.1, 0.1996, 1, 10, 50 give z_ndc −1, 0, 0.8036, 0.9840, +1
lesson2-checkpoints-z_fighting_appears_far_away_and_a_farther_near_plane_removes_it-about = (2.9) two walls 2e-5 apart: over 10% fight beyond d = 20, under 0.1% before 5, hardly any with near = 1
lesson2-checkpoints-near_plane_clipping_cuts_at_t_and_dividing_first_flips_the_corner-about = (2.11) z + w = 6.6667, 6.6667, −4.4444; t = 0.6; p = (−0.3, 0.64, −1, 1), q = (0.9, 0.64, −1, 1); nothing below a–b
lesson2-checkpoints-back_face_culling_drops_the_clockwise_triangles-about = (2.10) Cull::Back drops clockwise triangles only; a closed mesh looks the same
lesson2-checkpoints-centroid-barycentrics-are-one-third-1 = the centroids of 5 triangles (both windings, thin, 1500 px wide); worst (α, β, γ) = ({ $x }, { $y }, { $z })
lesson2-checkpoints-centroid-barycentrics-are-one-third-2 = At (a + b + c)/3 each of α, β, γ must be ⅓. −⅓ means a clockwise triangle's edge functions were divided by |area| instead of the signed area; other values mean α is not E_bc(p)/E_bc(a) (the edge opposite a, over the doubled area).
lesson2-checkpoints-barycentrics-sum-to-one-1 = max |α + β + γ − 1| over { $n } random points ({ $outside } outside) of 5 triangles
lesson2-checkpoints-barycentrics-sum-to-one-2 = α + β + γ = 1 holds only if all three edge functions are divided by the same doubled area E_ab(c) = E_bc(a) = E_ca(b); dividing by |area|, by a different area each, or using an edge function of the wrong edge breaks it.
lesson2-checkpoints-point-is-rebuilt-from-barycentrics-1 = max |α·a + β·b + γ·c − p| / (triangle size) over { $n } random points in and around 5 triangles of 8 to 1500 px (worst { $worst_px } px)
lesson2-checkpoints-point-is-rebuilt-from-barycentrics-2 = If p comes back mirrored or shifted, the coordinates are paired with the wrong vertices: α goes with a and is E_bc(p), the edge opposite a, over the doubled area; β with b (E_ca), γ with c (E_ab).
lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-1 = { $name } { $hit }/6{ $v3 }
lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-2 = rectangle: { $v1 } lit, columns { $v2 }, screen rows { $v3 }
lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-3 = one triangle per edge kind, both windings, drawn with `draw` on 16×16 and read from the written image (rows top-down); each edge passes through 6 centres
lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-4 = top 6/6, bottom 0/6, left 6/6, right 0/6; rectangle 35 lit, columns 2–8, screen rows 3–7
lesson2-checkpoints-top-left-rule-owns-top-and-left-edges-5 = Top and bottom swapped: "top" was judged in image rows (y down) against edge functions in screen y (up); a top edge is horizontal with the triangle below it on screen (at lower y). Left and right swapped, or only one winding failing: the edge direction was not flipped with the triangle's orientation before classifying top/left edges.
lesson2-checkpoints-centre-on-an-edge-is-covered-by-exactly-one-triangle-1 = figure 3: two triangles (one clockwise) sharing the edge (2, 0)–(14, 12), i.e. y = x − 2
lesson2-checkpoints-centre-on-an-edge-is-covered-by-exactly-one-triangle-2 = 1 shared edge, 12 centres on it, 12 covered once, 0 pixels covered twice
lesson2-checkpoints-centre-on-an-edge-is-covered-by-exactly-one-triangle-3 = { $v1 } shared edge(s), { $centres } centres on it, { $once } once, { $doubled } twice, { $holes } holes; { $v6 } pixels covered twice
lesson2-checkpoints-centre-on-an-edge-is-covered-by-exactly-one-triangle-4 = A centre whose edge function is exactly 0 must go to one triangle: test `E > 0 || (E == 0 && the edge is top or left)`. `E >= 0` gives it to both (double hits), `E > 0` to neither (holes). Both triangles must also evaluate the shared edge the same way (anchored at the same end), or rounding decides differently for each.
lesson2-checkpoints-centres-on-vertices-are-covered-once-1 = a fan of 8 triangles around the centre (8.5, 8.5), and a 4×3 block of squares with corners on centres, split in 24 triangles
lesson2-checkpoints-centres-on-vertices-are-covered-once-2 = fan centre 1; the 6 interior vertex centres 1 each; 0 pixels covered twice
lesson2-checkpoints-centres-on-vertices-are-covered-once-3 = fan centre { $fan_count }; interior vertices { $vertex_counts }; { $v3 } pixels covered twice; every centre inside the block once: { $inside_ok }
lesson2-checkpoints-centres-on-vertices-are-covered-once-4 = A centre on a vertex lies on two edges of every triangle around it; it is covered only where both ties (E = 0) fall on top or left edges, which holds for exactly one triangle. 0 or 2+ means ties are broken by `>=`/`>` or the top/left flags ignore the triangle's winding.
lesson2-label-edge-top = top
lesson2-label-edge-bottom = bottom
lesson2-label-edge-left = left
lesson2-label-edge-right = right
# tiling.rs
lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-1 = quarter-pixel jitter, w = 1
lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-2 = float jitter, w in [0.5, 3]
lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-3 = { $name }: { $n } centres, { $holes } holes, { $doubled } double hits, { $on_edge } exactly on an edge, { $v6 } triangles drawn
lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-4 = two 7×7-quad grids on 64×64 (seed 2024), interior vertices jittered ±1.5 px, quads split on random diagonals, random windings, through `prepare`
lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-5 = 0 holes and 0 double hits over the 3136 centres inside each grid (and some centres exactly on edges)
lesson2-tiling-jittered-triangulated-grid-has-no-gaps-and-no-double-hits-6 = Holes or double hits along jittered shared edges mean the two triangles disagree about centres on (or within rounding of) their common edge: evaluate a shared edge the same way from both sides (same anchor vertex, so the values are exactly negated) and break E = 0 ties with the top-left rule.
lesson2-tiling-sliver-triangles-are-not-lost-or-doubled-1 = a fan of { $n } slivers around the centre (32.5, 32.5), { $v2 } px wide at the rim, and a strip of { $m } needles 0.15 px wide, on 64×64
lesson2-tiling-sliver-triangles-are-not-lost-or-doubled-2 = all { $checked } centres inside covered once; 0 double hits; 0 outside covered
lesson2-tiling-sliver-triangles-are-not-lost-or-doubled-3 = { $lost } lost, { $doubled } double hits, { $outside } covered outside, of { $checked } inside centres
lesson2-tiling-sliver-triangles-are-not-lost-or-doubled-4 = A sliver covers few centres, many of them within rounding of an edge: if some vanish or double, the two triangles of a shared edge compute its edge function differently (use one setup per edge, anchored at the same end) or a tie rule other than top-left decides E = 0.
lesson2-tiling-degenerate-triangles-cover-nothing-1 = 4 zero-area triangles whose lines pass through centres (collinear, repeated vertex, a point, a flat horizontal one), drawn on 16×16
lesson2-tiling-degenerate-triangles-cover-nothing-2 = ScreenTriangle::new rejects 4 of 4; 0 fragments; 0 pixels lit; 4 skipped
lesson2-tiling-degenerate-triangles-cover-nothing-3 = rejected { $screen_none } of 4; { $fragments } fragments; { $v3 } pixels lit; { $v4 } skipped ({ $degenerate } degenerate, { $non_finite } non-finite)
lesson2-tiling-degenerate-triangles-cover-nothing-4 = Reject a triangle whose doubled area is 0 (or not finite) before scanning: its barycentrics divide by zero (NaN), and an `E >= 0` test lights the pixels on its line.
lesson2-tiling-bounding-box-is-clamped-to-the-image-1 = on 64×48: a triangle far larger than the image, one hanging off the left edge, one wholly off-screen
lesson2-tiling-bounding-box-is-clamped-to-the-image-2 = { $want_huge }; { $want_partial }; None; 0 pixels outside; scan = brute force
lesson2-tiling-bounding-box-is-clamped-to-the-image-3 = { $huge_box }; { $partial_box }; { $off_box }; { $outside_image } outside; scan { $scanned }, brute force { $brute }
lesson2-tiling-bounding-box-is-clamped-to-the-image-4 = Clamp x₀ to 0 and x₁ to W − 1 (not W): min(W, …) scans a column past the image and writes out of bounds. Shrink to centres first: x₀ = ⌈min − ½⌉, x₁ = ⌊max − ½⌋; a plain floor/ceil tests a useless extra row and column, and an empty box (x₀ > x₁) must mean no scan.
# depth_checks.rs
lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-1 = corner { $k } pixel ({ $x }, { $y }): { $got } (T{ $nearer }'s plane { $want })
lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-2 = a fresh { $v1 }×{ $v2 } buffer; then T0, T1, T2 of the cyclic overlap drawn into it
lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-3 = every depth +∞ at first (2.6); afterwards +∞ exactly where nothing drew, and at each corner the nearer triangle's z (±1e-5), about −0.4 against the other's +0.4
lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-4 = fresh buffer all +∞: { $all_infinite }; uncovered pixels still +∞: { $empty }; { $v3 }
lesson2-depth_checks-depth-buffer-starts-at-infinity-and-keeps-the-nearest-5 = (2.6) clear the depth buffer to +∞ (f32::INFINITY), not 0 or 1: with 0 no fragment passes z < 0 behind the camera's half of NDC; (2.7) on a pass store the fragment's z, else leave the buffer as it is.
lesson2-depth_checks-cyclic-triangles-are-drawn-correctly-in-every-submission-order-1 = the three cyclic triangles (T0 over T1 over T2 over T0), drawn in each of the 6 orders
lesson2-depth_checks-cyclic-triangles-are-drawn-correctly-in-every-submission-order-2 = the same winner at every pixel in every order; at corner k the triangle k − 1 (z −0.4 against +0.4)
lesson2-depth_checks-cyclic-triangles-are-drawn-correctly-in-every-submission-order-3 = order T{ $v1 } T{ $v2 } T{ $v3 }: { $d } pixels differ from order T0 T1 T2; corners with the wrong winner { $wrong }
lesson2-depth_checks-cyclic-triangles-are-drawn-correctly-in-every-submission-order-4 = with a depth test the order must not matter: if it does, the test is not z < stored (2.7) — `<=` lets a later triangle win ties, a missing store keeps comparing against +∞ — or the stored depth is not NDC z
lesson2-depth_checks-painters-algorithm-fails-on-the-cyclic-overlap-in-every-order-1 = T{ $v1 }T{ $v2 }T{ $v3 } wrong at { $w }
lesson2-depth_checks-painters-algorithm-fails-on-the-cyclic-overlap-in-every-order-2 = the cyclic triangles drawn with no depth test (each fragment replaces the stored one), in all 6 orders
lesson2-depth_checks-painters-algorithm-fails-on-the-cyclic-overlap-in-every-order-3 = at least one corner wrong in every order: somewhere a triangle is drawn after one it should lie under
lesson2-depth_checks-painters-algorithm-fails-on-the-cyclic-overlap-in-every-order-4 = the painter's pipeline must overwrite unconditionally (depth_test → true); if an order comes out right, the triangles are no longer cyclic (check z_at_corner: each is nearer at one corner, farther at the other)
lesson2-depth_checks-ndc-z-of-known-view-depths-follows-the-hyperbola-1 = the pipeline's perspective (1.5) with near 0.1, far 50, at view depths 0.1, 10/50.1, 1, 10, 50
lesson2-depth_checks-ndc-z-of-known-view-depths-follows-the-hyperbola-2 = z_ndc = 1.0040080 − 0.2004008/d: −1, 0, 0.8036072, 0.9839679, +1; and d back from z (2.8)
lesson2-depth_checks-ndc-z-of-known-view-depths-follows-the-hyperbola-3 = { $v1 }; d from z within { $back } (relative)
lesson2-depth_checks-ndc-z-of-known-view-depths-follows-the-hyperbola-4 = z_ndc = (f + n)/(f − n) − 2fn/((f − n)·d) is the third row of (1.5) divided by w = d: a linear z means w was not −z_view; near → +1 means the z scale of M_ortho has the lecture's sign (1.9)
lesson2-depth_checks-z-fighting-appears-far-away-and-a-farther-near-plane-removes-it-1 = a poster 2e-5 in front of a wall, both from depth 2 to 50, drawn wall first, 440×300, near 0.1 and near 1
lesson2-depth_checks-z-fighting-appears-far-away-and-a-farther-near-plane-removes-it-2 = near 0.1: under 0.1% of the poster shows the wall at d < 5, over 10% at d ≥ 20; near 1: under 5% as many wall pixels
lesson2-depth_checks-z-fighting-appears-far-away-and-a-farther-near-plane-removes-it-3 = near 0.1: { $v1 }; near 1: { $v2 }
lesson2-depth_checks-z-fighting-appears-far-away-and-a-farther-near-plane-removes-it-4 = z-fighting comes from the rounding of z_ndc far away (2.9); none at all means the poster does not lie in front (check GAP and the draw order), fighting near the camera means the depth is not interpolated in f32 NDC z with the screen weights (3.4)
lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-1 = a model
lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-2 = the tutor's assets are missing
lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-3 = a counter-clockwise triangle and its reverse; the torus with the course's camera at 160×160
lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-4 = the counter-clockwise one drawn, the clockwise one culled (drawn with Cull::None); on the torus the { $back } clockwise triangles culled and the picture the same (≤ 2 pixels)
lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-5 = ccw: { $kept } pieces, cw: { $dropped } (Cull::None: { $both }); torus: { $culled } culled, { $differ } pixels differ
lesson2-depth_checks-back-face-culling-drops-the-clockwise-triangles-6 = (2.10) a triangle faces away when its screen winding is clockwise, E_ab(c) = area2 < 0 with y up; culling the positive ones drops the front faces, and testing before the divide by w gets triangles that cross w = 0 wrong
lesson2-depth_checks-near-plane-clipping-cuts-at-t-and-dividing-first-flips-the-corner-1 = a = (−1.5, −0.8, −4), b = (1.5, −0.8, −4), c = (0.5, 1.6, 1) in view space; 90° field of view, near 1, far 10; 240×240
lesson2-depth_checks-near-plane-clipping-cuts-at-t-and-dividing-first-flips-the-corner-2 = z + w = 6.6667 at a and b, −4.4444 at c; t = 0.6; a 4-corner polygon with p = (−0.3, 0.64, −1, 1) and q = (0.9, 0.64, −1, 1) (±1e-5); the draw covers no pixel below a–b, the triangle divided first more than 1000 there
lesson2-depth_checks-near-plane-clipping-cuts-at-t-and-dividing-first-flips-the-corner-3 = z + w = { $v1 }, { $v2 }, { $v3 }; t = { $t }; polygon { $polygon }; below a–b: clipped { $right_below }, divided first { $wrong_below }
lesson2-depth_checks-near-plane-clipping-cuts-at-t-and-dividing-first-flips-the-corner-4 = (2.11) clip before the divide: d = z + w, t = d_a/(d_a − d_b) from the inside corner, cut the position and the attributes at the same t; dividing by a negative w flips the corner through the eye
# mistakes.rs
lesson2-mistakes-bary-suspects-1 = the weights are rotated: α belongs to vertex a and comes from the edge opposite it, E(b, c, p) (2.1)
lesson2-mistakes-bary-suspects-2 = the signs are flipped: each edge function must be taken the way round (2.1) gives it — α from E(b, c, p) = (c − b) × (p − b), β from E(c, a, p), γ from E(a, b, p) — and divided by A = E(a, b, c), not −A
lesson2-mistakes-bary-suspects-3 = divided by |A|: for a clockwise triangle the edge functions and A = E(a, b, c) are both negative, so divide by the signed A, not |A|, and α, β, γ stay positive inside
lesson2-mistakes-bary-suspects-4 = the edge functions were not divided by the doubled area: α, β, γ = E/A must sum to 1 (2.2)
lesson2-mistakes-bary-suspects-5 = divided by the triangle's area, not its doubled area: A = E(a, b, c) is twice the area, and α, β, γ = E/A sum to 1 (2.2)
lesson2-mistakes-bary-suspects-6 = α and β are swapped: α = E(b, c, p)/A belongs to a, β = E(c, a, p)/A to b (each weight comes from the edge opposite its vertex)
lesson2-mistakes-bary-suspects-7 = α and γ are swapped: α = E(b, c, p)/A belongs to a, γ = E(a, b, p)/A to c (each weight comes from the edge opposite its vertex)
lesson2-mistakes-bary-suspects-8 = β and γ are swapped: β = E(c, a, p)/A belongs to b, γ = E(a, b, p)/A to c
lesson2-mistakes-bary-suspects-9 = absolute values were taken: the weights are signed (negative outside the triangle), divide by the signed area
lesson2-mistakes-bary-hint-1 = α, β, γ are E(b, c, p)/A, E(c, a, p)/A, E(a, b, p)/A with E(a, b, p) = (b − a) × (p − a) and A = E(a, b, c) = { $a } here (2.1), (2.2): at p that is { $v2 }
lesson2-mistakes-inside-hint-1 = only counter-clockwise triangles are covered: when the doubled area A is negative (clockwise), flip the edge functions' signs before testing them — a model seen from behind is clockwise
lesson2-mistakes-inside-hint-2 = only clockwise triangles are covered: your test wants the edge functions negative inside, which they are only for a clockwise triangle; multiply them by the sign of A so that inside is positive for both windings
lesson2-mistakes-inside-hint-3 = nothing is covered, not even a centroid: inside means all three edge functions have the sign of A, multiplied by that sign all three are positive (2.3)
lesson2-mistakes-inside-hint-4 = a point beyond the edge b–c is covered: all three edge functions must pass, not one or two (2.3)
lesson2-mistakes-inside-hint-5 = expected both centroids covered and the point beyond b–c not, for either winding; yours answered { $v1 }, { $v2 } (centroids) and { $v3 }, { $v4 } (beyond b–c): a pixel is covered when E·sign(A) > 0 for all three edges (2.3)
lesson2-mistakes-coverage-suspects-1 = centres exactly on a shared edge are covered by both triangles (double hits): a tie, an edge function of exactly 0, counts only on a top or left edge (2.3) — `>= 0` on every edge is the usual cause
lesson2-mistakes-coverage-suspects-2 = centres exactly on an edge are covered by no triangle (gaps): a tie, an edge function of exactly 0, must count on a top or left edge (2.3) — `> 0` on every edge is the usual cause
lesson2-mistakes-coverage-suspects-3 = ties on horizontal edges go to the triangle below: a top edge, walked counter-clockwise with screen y up, is horizontal and goes left (b.x < a.x); yours takes the bottom edges (2.3)
lesson2-mistakes-coverage-suspects-4 = ties on slanted and vertical edges go to the triangle on the right: a left edge, walked counter-clockwise with screen y up, goes down (b.y < a.y); yours takes the edges that go up (2.3)
lesson2-mistakes-coverage-suspects-5 = ties on the clockwise triangles go to the wrong side: ask whether an edge is top or left after turning it counter-clockwise — flip a → b together with the edge function's sign when A < 0 (2.3)
lesson2-mistakes-fan-hint-1 = ties go to the wrong triangle: walking a counter-clockwise triangle's edge a → b, a left edge goes down (b.y < a.y) and a top edge is horizontal going left (b.y = a.y, b.x < a.x), screen y up (2.3); flip the edge's direction together with its sign for clockwise triangles
lesson2-mistakes-fan-hint-2 = centres away from the edges are wrong too: check inside_covers_both_windings first
lesson2-mistakes-depth-hint-1 = reversed depth test: the smaller NDC z is nearer (near plane → −1, far → +1), so `z < stored` wins; `z > stored` keeps the farthest surface and the model is drawn inside out
lesson2-mistakes-depth-hint-2 = a tie replaced the stored fragment: use z < stored, not ≤, so the earlier triangle keeps a pixel of equal depth
lesson2-mistakes-depth-hint-3 = compared |z|: NDC z is signed, −1 at the near plane, so −0.2 is nearer than 0.6 and −0.5 nearer than 0.3 — compare z itself
lesson2-mistakes-depth-hint-4 = every fragment replaces the stored one: that is no depth test, the last triangle drawn wins
lesson2-mistakes-depth-hint-5 = nothing beats the cleared buffer: the depth buffer starts at +∞ and any finite z is nearer
lesson2-mistakes-depth-hint-6 = the depth test is one comparison, z < stored_z: true when the fragment is nearer (smaller z), false on a tie, true against the cleared +∞
# practice.rs
lesson2-practice-task-barycentric = (2.1), (2.2) the edge functions at p divided by the doubled signed area: α from the edge opposite a, β opposite b, γ opposite c
lesson2-practice-task-inside = (2.3) whether p is covered: inside all three edges for either winding, and on an edge only when it is a top or left edge
lesson2-practice-task-depth_test = whether a fragment at NDC z replaces the stored one: the smaller z wins, a tie keeps the stored one
lesson2-practice-start = Start with the edge function E(a, b, p) = (b − a) × (p − a) = (b.x − a.x)(p.y − a.y) − (b.y − a.y)(p.x − a.x) (glam: (b - a).perp_dot(p - a)). barycentric: α = E(b, c, p)/A, β = E(c, a, p)/A, γ = E(a, b, p)/A with A = E(a, b, c). inside: multiply the three by the sign of A so inside is positive for both windings; covered when all are > 0, or one is exactly 0 on a top or left edge. depth_test: one comparison.
lesson2-practice-picture-caption = A fan of eight triangles of both windings, every edge through pixel centres, with one triangle in front and one behind, each pixel coloured by your (α, β, γ); magenta marks a centre two fan triangles both covered.
lesson2-practice-barycentrics_at_the_vertices_centroid_and_a_point-about = (2.2) on a = (1, 1), b = (9, 2), c = (4, 8): (1, 0, 0) at a, ⅓ each at the centroid, the exact value at (5, 4)
lesson2-practice-barycentrics_of_a_clockwise_triangle_are_positive_inside-about = (2.2) the same triangle listed clockwise gives the same positive weights, in its own vertex order
lesson2-practice-inside_covers_both_windings-about = (2.3) the centroid is inside a counter-clockwise and a clockwise triangle; a point beyond an edge is not
lesson2-practice-shared_edges_are_covered_exactly_once-about = (2.3) on the 8-triangle fan, every pixel centre of the square, many exactly on edges, is covered by exactly one triangle
lesson2-practice-depth_test_keeps_the_nearer_fragment-about = smaller NDC z wins, a tie keeps the stored fragment, anything beats the cleared +∞
lesson2-practice-inside-covers-both-windings-1 = inside([{ $v1 }, { $v2 }, { $v3 }] ({ $v4 }), p = { $v5 })
lesson2-practice-shared-edges-are-covered-exactly-once-1 = the 8-triangle fan on [10.5, 38.5] × [4.5, 32.5], 4 of them clockwise; { $on_edges } centres lie on edges
lesson2-practice-shared-edges-are-covered-exactly-once-2 = every centre covered as often as the reference (once inside the square, including its bottom and left sides)
lesson2-practice-shared-edges-are-covered-exactly-once-3 = { $v1 } centres covered too often [{ $v2 }], { $v3 } too seldom [{ $v4 }]
lesson2-practice-depth-test-keeps-the-nearer-fragment-1 = depth_test(z, stored) for (−0.5, 0.3), (0.3, −0.5), (0.2, 0.2), (0.999, +∞), (−0.2, 0.6)
lesson2-label-clockwise = clockwise
lesson2-label-counter-clockwise = counter-clockwise
# scene.rs
lesson2-scene-load-1 = { $path }: "triangles" is empty; give at least one [v0, v1, v2]
lesson2-scene-load-2 = { $path }: none of its { $submitted } triangles can be drawn ({ $skipped }); check for numbers too large for f32 (over 3.4e38), triangles of zero area, or triangles wholly outside the view volume -w ≤ x, y, z ≤ w (behind the eye, w < 0, is always outside)
lesson2-scene-load-3 = { $path }: no triangle lands on the { $width }x{ $height } image; clip-space x/w and y/w must overlap [-1, 1]
lesson2-scene-skip-summary-1 = non-finite (NaN, infinite or over f32's range)
lesson2-scene-skip-summary-2 = degenerate (zero area)
lesson2-scene-skip-summary-3 = behind the near plane
lesson2-scene-skip-summary-4 = beyond the far plane
lesson2-scene-skip-summary-5 = outside the view volume
lesson2-scene-skip-summary-6 = { $n } { $what }
lesson2-scene-label-1 = top-left rule (2.3)
lesson2-scene-label-2 = naive E ≥ 0
lesson2-scene-label-3 = naive E > 0
lesson2-scene-skip-summary-culled = culled
lesson2-scene-skip-summary-none = none
# grid.rs
lesson2-label-grid-panel = { $covered } covered of { $bw }×{ $bh } = { $area } in the box · filled = centre inside (2.3) · dashed = box (2.5)
lesson2-figure-grid-which-learner = triangle { $index } of { $scene }
lesson2-figure-grid-which-lesson = the lesson's triangle
lesson2-figure-grid-cropped = , cropped to pixels x { $x0 }–{ $x1 }, y { $y0 }–{ $y1 } around vertex a
lesson2-figure-grid-caption = { $which } on a { $width }×{ $height } image, each pixel drawn as a { $z }×{ $z } square{ $cropped }. A pixel is covered (filled) exactly when its centre dot passes the inside test (2.3) with the edge functions E_bc, E_ca, E_ab (2.1); the dashed box is the clamped bounding box (2.5), the only pixels the scan tests.
lesson2-figure-grid-caption-small = The squares are too small here to write α β γ on; figure 5 shows the edge-function signs pixel by pixel.
lesson2-figure-grid-caption-labelled = On a few pixels α (top), β (lower left), γ (lower right) are written (2.2): all ≥ 0 inside and summing to 1; outside, the one belonging to the edge the centre is beyond is negative.
lesson2-number-grid-covered = figure 1: covered pixels
lesson2-number-grid-box = figure 1: bounding box
lesson2-number-grid-box-value = { $bw } × { $bh } = { $area } pixels
lesson2-number-grid-share = figure 1: share of the box covered
lesson2-number-grid-area = figure 1: triangle area
lesson2-number-grid-area-value = { $area } px² (≈ covered count)
lesson2-figure-grid-title = Which pixel centres are inside: edge functions on a zoomed pixel grid
# shading.rs
lesson2-shading-figure-1 = figure 2
lesson2-shading-figure-2 = figure 2: fragments drawn
lesson2-shading-figure-3 = figure 2: max |α + β + γ − 1|
lesson2-shading-figure-4 = figure 2: max |α·a + β·b + γ·c − p| (2.4)
lesson2-shading-figure-5 = { $rebuild_err } px over { $n } centres
lesson2-shading-figure-6 = a: α = 1 (red)
lesson2-shading-figure-7 = b: β = 1 (green)
lesson2-shading-figure-8 = c: γ = 1 (blue)
lesson2-shading-figure-9 = centroid: α{ $v1 } β{ $v2 } γ{ $v3 }
lesson2-shading-figure-10 = figure 2: barycentrics of the centroid
lesson2-shading-figure-11 = figure 2: barycentrics of p = .2a + .5b + .3c
lesson2-shading-figure-12 = your scene's triangles, each
lesson2-shading-figure-13 = the lesson's triangle
lesson2-shading-figure-14 = { $which } drawn by the rasterizer at { $width }×{ $height }{ $v4 } with the colour of each pixel set to its (α, β, γ) (2.2): red = α, green = β, blue = γ. Each vertex is pure red, green or blue; along the edge opposite a vertex its coordinate is 0, so that colour is missing there; the centroid is the grey (⅓, ⅓, ⅓). The ringed point p was made as .2a + .5b + .3c, and the library's barycentrics give those weights back (2.4).
lesson2-shading-figure-15 = (α, β, γ) as (red, green, blue)
lesson2-shading-figure-16 = Barycentric coordinates as colour
lesson2-figure-barycentric-shown = {" "}(shown { $zoom }× larger)
# shared.rs
lesson2-shared-legend-panel-1 = 0 fragments: not covered
lesson2-shared-legend-panel-2 = 1 fragment: covered once
lesson2-shared-legend-panel-3 = 2 fragments: a double hit
lesson2-shared-legend-panel-4 = 3 or more
lesson2-shared-legend-panel-5 = centre exactly on a shared edge
lesson2-shared-legend-panel-6 = … not covered by either: a hole
lesson2-shared-figures-1 = no two triangles share an edge: nothing to split
lesson2-shared-figures-2 = { $v1 } centres on the shared edge: { $v3 } covered once · { $v4 } twice · { $v5 } holes
lesson2-shared-figures-3 = Your scene ({ $name })
lesson2-shared-figures-4 = Two triangles, T0 and T1 (wound clockwise), share the edge from (2, 0) to (14, 12); it lies on y = x − 2, so it passes exactly through 12 pixel centres
lesson2-shared-figures-5 = { $which }. Each pixel is filled with the colour of the triangle that covers it; white rings mark the centres exactly on a shared edge (edge function 0.0). With the top-left rule (2.3) each such centre has one owner: { $v2 }.
lesson2-shared-figures-6 = No two triangles of this scene share an edge (same two screen vertices), so there is nothing to split; try assets/scenes/two_triangles.json.
lesson2-shared-figures-7 = They all go to T0, for which the edge is a left edge (T0 lies to its right); for T1 the same edge is a right edge.
lesson2-shared-figures-8 = A shared edge: every centre on it has exactly one owner
lesson2-shared-figures-9 = shared edges
lesson2-shared-figures-10 = centres exactly on shared edges
lesson2-shared-figures-11 = … covered exactly once (top-left rule)
lesson2-shared-figures-12 = { $v1 }: { $v2 } twice, { $v3 } holes
lesson2-shared-figures-13 = whole image, top-left rule
lesson2-shared-figures-14 = Fragments per pixel over all triangles, with no depth test. Top-left rule (2.3): every centre on the shared edge is counted once, { $v1 } pixels anywhere are counted twice{ $v2 }. The naive E ≥ 0 test (all three edge functions ≥ 0) gives those centres to both triangles: { $v3 } double hits, which blending or a depth tie would show as seams. The naive E > 0 test gives them to neither: { $v4 } holes (red rings), the cracks of a mesh with gaps. The naive tests are written in this lesson only, for this picture.
lesson2-shared-figures-15 = shared edges
lesson2-shared-figures-16 = centres exactly on shared edges
lesson2-shared-figures-17 = … hit once with the top-left rule
lesson2-shared-figures-18 = … hit twice with naive E ≥ 0
lesson2-shared-figures-19 = … not hit (holes) with naive E > 0
lesson2-shared-figures-20 = pixels hit twice anywhere (top-left rule)
lesson2-shared-figures-21 = Fragments per pixel: the top-left rule against two naive tests
lesson2-shared-owner-tally-1 = { $n } in T{ $k }
lesson2-shared-fragment-counts-1 = fragments, top-left rule (pixels covered, once each)
lesson2-shared-fragment-counts-2 = { $right } (= { $v2 } pixels + { $v3 } second hits)
lesson2-shared-fragment-counts-3 = fragments, naive E ≥ 0
lesson2-shared-fragment-counts-4 = { $inclusive } = { $right } + { $v3 } second hits on the shared edge + { $outer_extra } centres on an outer edge that is not top or left
lesson2-shared-fragment-counts-5 = fragments, naive E > 0
lesson2-shared-fragment-counts-6 = { $strict } = { $right } − { $v3 } holes on the shared edge − { $outer_lost } centres on an outer top or left edge
lesson2-shared-figures-2-edges = { $v1 } centres on the shared edges: { $v3 } covered once · { $v4 } twice · { $v5 } holes
lesson2-figure-shared-edge-no-owners = there are none here
lesson2-label-legend = legend
lesson2-figure-counts-overlap = {" "}(where your triangles overlap, which is not a shared edge)
# scan.rs
lesson2-scan-frame-1 = E_bc { $v1 }, E_ca { $v2 }, E_ab { $v3 }
lesson2-scan-figure-1 = box (2.5): { $bw } × { $bh } = { $total } pixels to test
lesson2-scan-figure-2 = pixel ({ $x }, { $y }): E_bc { $v3 }, E_ca { $v4 }, E_ab { $v5 } → { $v6 }; covered so far { $covered_so_far } of { $total } in the box
lesson2-scan-figure-3 = row { $y }
lesson2-scan-figure-4 = rows { $y }–{ $last }
lesson2-scan-figure-5 = { $rows } of { $y0 }–{ $y1 } done: { $covered_so_far } of { $total } pixels in the box covered so far
lesson2-scan-figure-6 = done: { $covered_total } of { $total } covered ({ $share } %)
lesson2-scan-figure-7 = one pixel per frame
lesson2-scan-figure-8-one = 1 row per frame
lesson2-scan-figure-8 = { $rows_per_frame } rows per frame
lesson2-scan-figure-9 = The bounding-box scan, step by step (animated)
lesson2-scan-figure-10 = The scan visits every pixel of the clamped bounding box (2.5), bottom row first, left to right, { $mode }. { $v2 } For each it evaluates E_bc, E_ca, E_ab at the centre (2.1), signs flipped for a clockwise triangle so inside is positive; the pixel is covered (blue) only when all three are > 0 (or = 0 on a top or left edge, 2.3); tested pixels that fail turn grey. The status line counts the pixels covered so far out of all the pixels in the box.
lesson2-scan-figure-11 = pixels tested
lesson2-scan-figure-12 = pixels covered
lesson2-scan-figure-13 = GIF size
lesson2-scan-figure-14 = { $v1 } kB
lesson2-label-scan-in = in
lesson2-label-scan-out = out
lesson2-figure-scan-by-pixel = The current pixel is ringed (green: covered, red: not) and its three signs are written beside it and above the frame.
lesson2-figure-scan-by-rows = The box is too large to show pixel by pixel, so each frame finishes some rows.
lesson2-number-scan-frames = frames
# zbuffer.rs
lesson2-zbuffer-depth-labels-1 = T{ $front } { $v2 } < T{ $back } { $v4 }
lesson2-zbuffer-painter-figure-1 = T{ $nearer } is nearer
lesson2-zbuffer-painter-figure-2 = painter T{ $v1 }, T{ $v2 }, T{ $v3 }: { $bad } px wrong
lesson2-zbuffer-painter-figure-3 = depth test (2.7), any order
lesson2-zbuffer-painter-figure-4 = triangle outlines
lesson2-zbuffer-painter-figure-5 = corner the painter gets wrong
lesson2-zbuffer-painter-figure-6 = Why the painter's algorithm fails: three triangles that overlap in a cycle
lesson2-zbuffer-painter-figure-7 = Each triangle is a long wedge, far (z = { $v1 }) at its base and near (z = { $v2 }) at its tip, so T0 lies over T1 at one corner, T1 over T2 at the next and T2 over T0 at the third. The painter's algorithm draws back to front and lets the last triangle win; here there is no back to start from: the three have the same mean depth ({ $v3 }), and in any order a triangle drawn after one it should be under covers it. Left and middle: two of the six orders, wrong at the ringed corners. { $v4 } of the 6 orders fail, at { $v5 } corners, with { $least }–{ $worst } wrong pixels. Right: the depth buffer keeps at every pixel the nearest fragment (2.7), and all 6 orders give { $v8 } the same picture. Labels: NDC z of the two triangles at each corner (smaller is nearer), from z = 0.6 − 1.2·s with s the share of the way from base to tip: s = 5/6 gives −0.4, s = 1/6 gives +0.4.
lesson2-zbuffer-painter-figure-8 = painter: orders that get a corner wrong
lesson2-zbuffer-painter-figure-9 = { $v1 } of 6
lesson2-zbuffer-painter-figure-10 = painter: wrong pixels per order
lesson2-zbuffer-painter-figure-11 = depth buffer: pixels that differ between orders
lesson2-zbuffer-steps-figure-1 = every depth +∞
lesson2-zbuffer-steps-figure-2 = (2.6) cleared: z_buf = +∞
lesson2-zbuffer-steps-figure-3 = T{ $k } { $v2 } vs stored { $v3 } (T{ $other }): { $verdict }
lesson2-zbuffer-steps-figure-4 = (2.7) + T{ $k }: { $replaced } stored, { $v3 } rejected
lesson2-zbuffer-steps-figure-5 = +∞: cleared, nothing drawn yet
lesson2-zbuffer-steps-figure-6 = z = −0.6, a tip (near)
lesson2-zbuffer-steps-figure-7 = z = +0.6, a base (far)
lesson2-zbuffer-steps-figure-8 = fragment rejected: z ≥ stored, buffer unchanged
lesson2-zbuffer-steps-figure-9 = the triangle just drawn
lesson2-zbuffer-steps-figure-10 = T{ $k }: fragments = onto +∞ + replaced a farther one + rejected
lesson2-zbuffer-steps-figure-11 = The depth buffer, step by step: clear to +∞, compare, replace
lesson2-zbuffer-steps-figure-12 = The buffer of the cyclic triangles drawn in the order T0, T1, T2, shown as an image: NDC z through the colour map of the bar (dark near, bright far), +∞ in slate. (2.6) Before the first triangle every depth is +∞, so T0's fragments all pass. (2.7) Each later fragment is compared with the depth stored at its pixel: nearer (smaller z), it replaces it (and its colour); otherwise it is dropped and the buffer keeps what it had (red). T1 is rejected where it passes under T0's tip; T2 replaces T0's base and is rejected under T1's tip. The labels give the two depths the test compared at each corner. Each triangle's fragments are the pixels it covers: those stored plus those rejected.
lesson2-figure-painter-all = All
lesson2-figure-painter-not-all = Not all
lesson2-figure-painter-exactly = exactly
lesson2-figure-painter-not-quite = not quite
lesson2-number-painter-some = some
lesson2-label-zbuffer-replaces = replaces
lesson2-label-zbuffer-rejected = rejected
# depth.rs
lesson2-depth-buffer-figure-1 = z_ndc over all of [−1, 1]
lesson2-depth-buffer-figure-2 = z_ndc over its own range
lesson2-depth-buffer-figure-4 = d from z_ndc, (2.8)
lesson2-depth-buffer-figure-5 = +∞: cleared (2.6), no fragment
lesson2-depth-buffer-figure-6 = smallest value of the bar: nearest
lesson2-depth-buffer-figure-7 = largest: farthest
lesson2-depth-buffer-figure-8 = The depth buffer as an image
lesson2-depth-buffer-figure-9 = { $name } drawn with the course's camera (eye 10 units away, near { $n }, far { $f }), keeping at each pixel the NDC z of the nearest fragment. Left: the buffer with the colour map over the whole range [−1, 1]: the model is one flat colour, because all its depths lie in [{ $z_lo }, { $z_hi }], { $spread }% of the range, crowded toward +1 by the hyperbola (2.8). Middle: the same values over their own range show the shape. Right: each z turned back into the view depth d = 2fn/((f + n) − z·(f − n)), { $d_lo } to { $d_hi } units: the buffer holds enough to recover it. Slate: +∞, the clear value, where no triangle drew.
lesson2-depth-buffer-figure-10 = depth buffer: pixels with a fragment
lesson2-depth-buffer-figure-11 = { $covered } of { $v2 }
lesson2-depth-buffer-figure-12 = depth buffer: z_ndc range
lesson2-depth-buffer-figure-13 = [{ $z_lo }, { $z_hi }] ({ $spread }% of [−1, 1])
lesson2-depth-buffer-figure-14 = depth buffer: view depth range
lesson2-depth-buffer-figure-15 = [{ $d_lo }, { $d_hi }]
lesson2-depth-band-text-1 = d { $lo }–{ $hi }: { $w } of { $n }
lesson2-depth-precision-figure-1 = view depth d = −z_view
lesson2-depth-precision-figure-2 = z_ndc, near { $n }, far { $f } (2.8)
lesson2-depth-precision-figure-3 = z = { $z } at d = { $v2 }
lesson2-depth-precision-figure-4 = view depth d = −z_view
lesson2-depth-precision-figure-5 = z_ndc for d from { $n } to { $zoom_to } (2.8)
lesson2-depth-precision-figure-6 = z = 0 at d = { $v1 }
lesson2-depth-precision-figure-7 = z = 0.9 at d = { $v1 }
lesson2-depth-precision-figure-8 = view depth d = −z_view
lesson2-depth-precision-figure-9 = Δd: depth one f32 step of z_ndc spans
lesson2-depth-precision-figure-10 = near { $n } (the course's)
lesson2-depth-precision-figure-11 = near 1
lesson2-depth-precision-figure-12 = (2.8) z_ndc against view depth
lesson2-depth-precision-figure-13 = zoomed: d from { $n } to { $zoom_to }
lesson2-depth-precision-figure-14 = (2.9) what one f32 step of z resolves
lesson2-depth-precision-figure-15 = near { $n }: the wall shows through ({ $v2 } px)
lesson2-depth-precision-figure-16 = near 1: { $v1 } px
lesson2-depth-precision-figure-17 = the poster, drawn second, should hide the wall
lesson2-depth-precision-figure-18 = the wall, behind it by 2e-5: seen = z-fighting
lesson2-depth-precision-figure-19 = z_ndc is not linear in depth: precision far away, and z-fighting
lesson2-depth-precision-figure-20 = Top left: NDC z of a point at view depth d, through the pipeline's projection with the course's near { $n } and far { $f }. It is (2.8), a hyperbola: half of [−1, 1] is used up by d = { $d0 }, z = 0.9 is reached at d = { $d9 } and 0.99 at d = { $d99 }; everything beyond shares the last 1%. Top middle: the same curve for d up to { $zoom_to }, where it does all its climbing. Top right: the depth difference that one step of an f32 z spans, (2.9): it grows as d², to { $v7 } at d = { $f } with near { $n }; moving the near plane out to 1 makes it about ten times finer. Bottom: a red poster { $GAP } in front of a blue wall, both from depth 2 to 50 on the right, drawn wall first. Where the two depths differ by less than the rounding of z, the test (2.7) picks at random and the wall shows through (z-fighting): wall pixels per poster pixels, with near { $n }: { $v12 }; with near 1: { $v13 }.
lesson2-depth-precision-figure-21 = z_ndc = 0 at d (near { $n }, far { $f })
lesson2-depth-precision-figure-22 = { $d0 } = 2fn/(f + n)
lesson2-depth-precision-figure-23 = z_ndc = 0.9 at d
lesson2-depth-precision-figure-24 = z_ndc = 0.99 at d
lesson2-depth-precision-figure-25 = Δd of one f32 step at d = { $f }, near { $n }
lesson2-depth-precision-figure-26 = Δd of one f32 step at d = { $f }, near 1
lesson2-depth-precision-figure-27 = z-fighting, near { $n } (wall px of poster px)
lesson2-depth-precision-figure-28 = z-fighting, near 1
# clipping.rs
lesson2-clipping-top-view-1 = near plane d = n = 1
lesson2-clipping-top-view-2 = c (d = −1, behind)
lesson2-clipping-figure-1 = c/w = ({ $x }, { $y }): below the image
lesson2-clipping-figure-2 = top view: x across, depth d = −z_view up
lesson2-clipping-figure-3 = clipped in clip space, then divided
lesson2-clipping-figure-4 = divided by w first: { $below } px wrong
lesson2-clipping-figure-5 = the part in front of the near plane (drawn)
lesson2-clipping-figure-6 = the whole triangle
lesson2-clipping-figure-7 = near plane z + w = 0
lesson2-clipping-figure-8 = divided first: c flips through the eye
lesson2-clipping-figure-9 = Clipping at the near plane, before the divide
lesson2-clipping-figure-10 = A triangle with a and b 4 units in front of the camera and c 1 unit behind it (90° field of view, near 1, far 10). In clip space its distances to the near plane, z + w, are { $v1 } at a and b and { $v2 } at c (= (20/9)·(d − 1) for depths 4 and −1). The clipper (2.11) keeps a and b and cuts the edges c–a and b–c where z + w = 0: t = { $v3 }/({ $v4 } + { $v5 }) = { $v6 } of the way from a to c, the same from b: p = ({ $v7 }, { $v8 }) and q = ({ $v9 }, { $v10 }) at w = 1, on the near plane. Left: the top view; the green quadrilateral a, b, q, p is what is drawn, { $pieces } pieces fanned by prepare, { $fragments } pixels. Middle: the shared rasterizer's picture. Right: dividing first puts c at c/w = ({ $v13 }, { $v14 }) — w = −1 flips it through the eye to the other side — and the triangle a, b, c/w covers { $below } pixels below a–b, where nothing of the real triangle is.
lesson2-clipping-figure-11 = clipping: z + w at a, b, c
lesson2-clipping-figure-12 = clipping: t on a → c and b → c
lesson2-clipping-figure-13 = { $v1 } and { $v2 }
lesson2-clipping-figure-14 = clipping: corners of the clipped polygon
lesson2-clipping-figure-15 = clipping: pixels drawn, clipped / divided first
lesson2-clipping-figure-16 = clipping: pixels below a–b when divided first
lesson2-label-clipping-eye = eye
# culling.rs
lesson2-culling-winding-diagram-1 = counter-clockwise: E_ab(c) > 0, front, drawn
lesson2-culling-winding-diagram-2 = clockwise: E_ab(c) < 0, back, culled
lesson2-culling-figure-1 = no culling, no depth test: last drawn wins
lesson2-culling-figure-2 = Cull::Back, no depth test: { $wrong_without_depth } px wrong
lesson2-culling-figure-3 = Cull::Back and the depth test (2.7)
lesson2-culling-figure-4 = the winding on screen (y up)
lesson2-culling-figure-5 = front face: counter-clockwise on screen
lesson2-culling-figure-6 = back face: clockwise
lesson2-culling-figure-7 = Back-face culling: the winding on screen
lesson2-culling-figure-8 = { $name } with the course's camera, { $v2 } triangles; each pixel is coloured by the winding of the triangle it shows (shaded by its normal so the shape reads). The mesh lists every triangle counter-clockwise as seen from outside, so on screen a triangle facing the camera runs a → b → c counter-clockwise and its E_ab(c), twice its signed area and the denominator of (2.2), is positive; one facing away is clockwise (2.10). Top left: everything, no depth test — back faces drawn after front ones cover them. Top right: Cull::Back drops the { $culled } clockwise triangles before the scan, which removes every back face, but { $wrong_without_depth } pixels are still wrong where front faces overlap each other (the inner ring), so culling does not replace the depth test. Bottom left: both; it differs from the depth test alone by { $same } pixels and scans { $fragments } fragments instead of { $fragments2 }.
lesson2-culling-figure-9 = culling: triangles
lesson2-culling-figure-10 = culling: front-facing (counter-clockwise)
lesson2-culling-figure-11 = culling: dropped by Cull::Back
lesson2-culling-figure-12 = culling: fragments scanned, culled / not
lesson2-culling-figure-13 = culling: pixels that differ from the depth test alone
