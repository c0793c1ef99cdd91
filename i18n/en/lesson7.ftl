lesson7-title = Displacement mapping
lesson7-in-one-line = Displacement mapping moves the surface by a height map h(u, v) along its normal.
lesson7-formula-7_1-meaning = The shader moves the shading point along the interpolated, UNPERTURBED normal n by kn times the height.
lesson7-formula-7_2-meaning = The moved point is lit with the bump normal; only l, v and r² see the move, the pixel does not.
lesson7-formula-7_3-meaning = True displacement: each vertex moves along its own normal by kn times the height at its uv; the rasterizer then sees the new shape.
lesson7-formula-7_4-meaning = Midpoint subdivision: one new vertex per edge, shared by both of its triangles, each triangle split into four.
lesson7-formula-7_5-meaning = The tutor's height scale: a grey texel's value, times 8 % of the model's radius R. The course's raw scale moves points by up to 44 units.
lesson7-formula-7_6-meaning = The bump slope as rise over run: the height step over the length of one texel on the surface (the course's kh = 0.2 becomes W/|∂p/∂u|), so n' is the displaced surface's normal.
lesson7-summary = Displacement mapping moves the surface by a height map h(u, v) along its normal. Bump mapping (lesson 6) only tilts the normal. The GAMES101 displacement shader goes one step further: it moves the shading point, p' = p + kn·n·h(u, v) (7.1), along the UNPERTURBED normal n, and lights p' with the bump normal (7.2). But it runs in the fragment shader, after the rasterizer has decided which pixels the triangle covers and how deep it is: the moved point only feeds l, v and r² of the lighting. Coverage, depth and so the silhouette stay exactly those of the smooth mesh — a sphere stays a perfect disc. To change the shape, the geometry itself must move: subdivide the mesh until it has vertices where the height map has detail, with every edge's midpoint shared by the two triangles on its sides so no crack can open (7.4), then move each vertex along its own normal by kn·h(uv) (7.3). Now mortar grooves cut into the outline and bricks stand out of it. Scale: the course reads h as |RGB| on the 0–255 scale (up to 441) with kn = 0.1, so its shading point moves by up to 44 view units, four times the camera's distance — harmless for a lighting trick, but it would tear a mesh apart. The tutor reads h = |RGB|/√3 in [0, 1] with kn = 0.08·R, R the model's radius (7.5): moves of up to 8 % of the size, and bump slopes that match the displaced surface (7.6).
lesson7-step-1 = Read the height h(u, v) at the fragment's uv (7.5), and one texel to the right and one up.
lesson7-step-2 = Bump normal: n' = normalize(TBN·(−dU, −dV, 1)) with the slopes dU, dV of (7.6) (lesson 6's (6.3)).
lesson7-step-3 = Displacement in the shader: move the shading point along the unperturbed normal, p' = p + kn·n·h (7.1), and light p' with n' (7.2). Coverage and depth were fixed before the shader ran.
lesson7-step-4 = True displacement: subdivide L times (7.4). Each edge gets ONE midpoint, shared by the triangles on both sides; each triangle becomes four. V' = V + E, T' = 4T. The shape does not change yet: the midpoints lie on the flat triangles.
lesson7-step-5 = Move every vertex along its own normal: v' = v + kn·h(uv)·n (7.3). The copies of a vertex at a uv seam move by their mean move, so the mesh stays closed.
lesson7-step-6 = Recompute the normals from the moved faces and render as usual: coverage, depth and the silhouette now follow the heights.
lesson7-look-1 = Figure 1: bump and shader displacement look almost alike. The difference map is mostly rounding noise (0 or 1 of 255); the largest differences sit on bright bevels, where the steep highlight max(0, n·h)^150 reacts to the moved p. The outline is identical pixel for pixel.
lesson7-look-2 = Figure 2: with the course's 0–255 heights the shading point moves by tens of units; the light's 1/r² falloff and the highlight change a lot. The outline still does not move.
lesson7-look-3 = Figure 3: only the truly displaced mesh has a bumpy outline: notches at the mortar lines, bricks standing out. Its shading comes from the moved faces themselves.
lesson7-look-4 = Figure 4: the coverage that true displacement gained (green) and lost (magenta); cyan is the original outline, yellow the displaced one. Heights are ≥ 0, so the surface only grows.
lesson7-look-5 = Figure 5: the close-up at the outline: the asset's triangles, the subdivided ones (same flat shape), and the moved vertices reaching past the original outline.
lesson7-look-6 = Figure 6: the midpoint rule: the two triangles on an edge share its midpoint, so after the split (and after any move) they still meet.
lesson7-mod-run-1 = lesson 7 (displacement mapping)
lesson7-figures-shader-figure-1 = bump: n' at p
lesson7-figures-shader-figure-2 = displacement shader: n' at p' (7.1)
lesson7-figures-shader-figure-3 = |bump − displacement|
lesson7-figures-shader-figure-4 = mean |bump − displacement| over covered pixels (0–255)
lesson7-figures-shader-figure-5 = max |bump − displacement| (0–255)
lesson7-figures-shader-figure-6 = pixels whose colour changed
lesson7-figures-shader-figure-7 = pixels whose coverage changed
lesson7-figures-level-table-4 = (as loaded)
lesson7-figures-run-1 = kn = { $AMPLITUDE }·R = { $AMPLITUDE }·{ $r_shown } = { $kn_model_shown } model units = { $kn_model_shown }·{ $view_scale } = { $v7 } view units ({ $view_scale } view units per model unit: the model matrix's scale)
lesson7-figures-run-2 = Bump against displacement in the shader, the tutor's scale: same outline, slightly different light
lesson7-figures-run-3 = { $name }, { $v2 }×{ $v3 }. Left: Blinn-Phong with the bump normal at the interpolated point p. Middle: the same normal at p' = p + kn·n·h (7.1) (7.2), kn = { $v4 } view units (8 % of the radius, see the key numbers), so points move by up to kn·h_max = { $shown }·{ $max } = { $shown2 }, h_max being the largest height the drawn pixels read. Right: the difference of the 8-bit colours, mean { $mean } and at most { $max2 }/255: rounding noise, and the bevels' highlights, where the moved p changed l, v and r² the most. A move of { $v10 } next to lights about 40 units away barely changes the light. The outline is identical, pixel for pixel: the rasterizer had decided coverage before the shader ran.
lesson7-figures-run-4 = kn (view units)
lesson7-figures-run-5 = largest move of the shading point (view units)
lesson7-figures-run-6 = The same with the course's constants: h on 0–255, kn = 0.1 — huge moves, still the same outline
lesson7-figures-run-7 = GAMES101's displacement shader as the assignment has it: h = |RGB| of the nearest texel on the 0–255 scale (up to 441), kn = 0.1, kh = 0.2, the course's tangent frame (6.4). The shading point moves by up to kn·h_max = 0.1·{ $h } = { $v2 } view units (h_max, the largest |RGB| the drawn pixels read) — the camera is only 10 away. High points (the brick faces of the default map, h ≈ 350) jump past the camera and the lights' depth, are lit from behind and go dark; low ones (the mortar, h ≈ 70) keep some light. The coverage still changes in { $coverage_changed } pixels: moving p in the shader moves no pixel.
lesson7-figures-run-8 = largest move of the shading point (view units)
lesson7-figures-run-9 = subdivided ×{ $levels }, not moved
lesson7-figures-run-10 = displacement shader (7.1)
lesson7-figures-run-11 = true displacement (7.3)
lesson7-figures-run-12 = True displacement: the subdivided mesh with its vertices moved — now the outline changes
lesson7-figures-run-13 = Left: { $name } subdivided { $levels } times by the midpoint rule (7.4), { $triangles } → { $triangles2 } triangles, not yet moved: it looks like the original, since midpoints lie on the flat triangles ({ $changed } pixels of coverage differ from the original). Middle: the shader-only displacement of figure 1. Right: every vertex moved by kn·h(uv) along its normal (7.3), kn = { $v6 } model units, normals recomputed from the moved faces: the outline follows the heights — on the default bricks, the mortar notches it and the bricks stand out.
lesson7-figures-run-14 = subdivision levels
lesson7-figures-run-15 = vertices / triangles before
lesson7-figures-run-16 = vertices / triangles after
lesson7-figures-run-17 = largest vertex move (model units)
lesson7-figures-run-18 = covered pixels: original → displaced
lesson7-figures-run-19 = green: gained { $gained } px   magenta: lost { $lost } px
lesson7-figures-run-20 = grey: covered by both ({ $v1 } px), the displaced render dimmed
lesson7-figures-run-21 = cyan: original outline   yellow: displaced outline
lesson7-figures-run-22 = dashed orange: the region shown ×{ $zoom } on the right
lesson7-figures-run-23 = The two silhouettes: original coverage against truly displaced coverage
lesson7-figures-run-24 = From the id buffers of the two renders. Grey: covered by both (the displaced render, dimmed). Green: pixels true displacement gained, { $gained }; magenta: pixels it lost, { $lost }. Cyan is the outline of the original coverage (which the displacement shader keeps exactly), yellow that of the displaced mesh. Right: the dashed box, ×{ $zoom }. Covered pixels: { $covered } originally, + { $gained } gained − { $lost } lost = { $after } after. The heights are all ≥ 0 here, so the surface only grows; the yellow line dips where h is low (the mortar of the default bricks).
lesson7-figures-run-25 = pixels gained
lesson7-figures-run-26 = pixels lost
lesson7-figures-run-27 = pixels covered, original
lesson7-figures-run-28 = pixels covered, displaced
lesson7-figures-run-29 = coverage: both, gained, lost
lesson7-figures-run-30 = close-up ×{ $zoom }
lesson7-figures-run-31 = the asset's triangles (level 0)
lesson7-figures-run-32 = subdivided, level { $levels }
lesson7-figures-run-33 = vertices moved (7.3)
lesson7-figures-run-34 = the asset's triangles, dots: their vertices
lesson7-figures-run-35 = the subdivided triangles
lesson7-figures-run-36 = the original outline
lesson7-figures-run-37 = Close-up at the outline: the triangles before and after subdivision and displacement
lesson7-figures-run-38 = A { $side }×{ $side }-pixel box at the right edge of the outline, ×{ $zoom_w }, with the edges of the triangles that won a pixel. Left: the asset's own triangles (yellow, with their vertices) — far too coarse to carry the height map. Middle: after { $levels } levels, { $v5 }× as many (white), inside the same yellow triangles: the same flat shape. Right: the same vertices moved along their normals (7.3); the cyan line is the original outline, which the moved surface now reaches past.
lesson7-figures-run-39 = triangles per original triangle
lesson7-figures-run-40 = box (screen pixels)
lesson7-figures-run-41 = { $name }: { $vertices } vertices, { $triangles } triangles
lesson7-figures-run-42 = height map
lesson7-figures-run-43 = radius R (model units)
lesson7-figures-run-44 = the course's vertex colour (148, 121, 92)/255 — its displacement shader reads no colour texture, so --texture is not used
lesson7-figures-run-45 = kn, tutor's scale (7.5)
lesson7-figures-run-46 = subdivision levels
lesson7-figures-run-47 = vertices before → after
lesson7-figures-run-48 = triangles before → after
lesson7-figures-run-49 = vertices after subdivision that repeat another's position (uv seam copies, moved together)
lesson7-figures-run-50 = open edges (seams welded), before → after displacement
lesson7-figures-run-51 = max vertex displacement (model units)
lesson7-figures-run-52 = { $v1 } ({ $v2 } % of R)
lesson7-figures-run-53 = max shading-point move, tutor / course (view units)
lesson7-figures-run-54 = silhouette pixels gained / lost
lesson7-figures-run-55 = { $gained } / { $lost }
lesson7-figures-run-56 = coverage changed by the displacement shader
lesson7-figures-run-57 = { $coverage_changed } px (tutor), { $coverage_changed2 } px (course)
lesson7-figures-run-58 = mean |bump − displacement|, tutor / course (0–255)
lesson7-figures-run-59 = Subdivision levels (7.4): V' = V + E, E' = 2E + 3T (each edge splits in two, each triangle adds three inner edges), T' = 4T
lesson7-drawing-midpoint-figure-1 = a b c and b d c share edge bc: ONE midpoint m_bc for both
lesson7-drawing-midpoint-figure-2 = E' = 2E + 3T = 2·5 + 3·{ $v1 } = { $edges }: { $shared_by_two } inner, shared by two triangles; { $open } on the border
lesson7-drawing-midpoint-figure-3 = the two triangles abc, bdc
lesson7-drawing-midpoint-figure-4 = a new vertex at each edge's midpoint
lesson7-drawing-midpoint-figure-5 = m_bc, shared by both
lesson7-drawing-midpoint-figure-6 = abc's four children
lesson7-drawing-midpoint-figure-7 = bdc's four children
lesson7-drawing-midpoint-figure-8 = 1–3 keep a corner, 4 is the middle one
lesson7-drawing-midpoint-figure-9 = The midpoint rule (7.4): one new vertex per edge, four triangles per triangle
lesson7-drawing-midpoint-figure-10 = Two triangles (yellow edges) sharing edge bc, after one level of midpoint subdivision. Each edge got one new vertex (red) at its midpoint; the triangles on both sides of bc use the same m_bc (ringed), so their new edges meet and no crack can open, now or after the vertices move. Children 1–3 keep a corner, child 4 is the middle one; all keep the winding.
lesson7-drawing-midpoint-figure-11 = vertices before → after
lesson7-drawing-midpoint-figure-12 = triangles before → after
lesson7-drawing-midpoint-figure-13 = edges of the two triangles
lesson7-drawing-midpoint-figure-14 = edges after: E' = 2E + 3T
lesson7-checks-zero_height_map_changes_nothing-about = h ≡ 0: the displacement shader's image equals bump's, true displacement moves no vertex
lesson7-checks-shading_point_moves_along_n_by_kn_times_h-about = (7.1) p' − p = kn·h·n on both height scales (7.5)
lesson7-checks-displacement_uses_the_unperturbed_normal-about = (7.1) p moves along n even where the bump normal n' is tilted
lesson7-checks-displaced_vertices_move_by_exactly_kn_h_along_their_normals-about = (7.3) v' − v = kn·h(uv)·n for every vertex of a subdivided torus
lesson7-checks-subdivision_keeps_the_mesh_watertight-about = (7.4) every edge shared by two triangles, V' = V + E, T' = 4T
lesson7-checks-midpoints_have_unit_normals_and_averaged_uvs-about = (7.4) n_m = normalize(n_a + n_b), uv_m and m the averages
lesson7-checks-subdivision_alone_keeps_the_silhouette-about = (7.4) midpoints lie on the flat triangles: coverage unchanged
lesson7-checks-shader_keeps_the_silhouette_but_true_displacement_changes_it-about = (7.1) moves no pixel; (7.3) grows the outline by the expected amount
lesson7-checks-seam_copies_move_together_so_no_crack_opens-about = uv seam copies move by one shared vector; split, they crack
lesson7-checks-course_constants_reproduce_the_games101_displacement_shader-about = the lesson's course-scale shader equals src/games101.rs's
lesson7-checks-bump_normal_matches_the_truly_displaced_surface-about = (7.6) the bump slope equals the slope of the displaced surface
lesson7-checks-asset-1 = the asset loads
lesson7-checks-asset-2 = run `cargo run --release --bin make-assets`
lesson7-checks-bricks-1 = the asset loads
lesson7-checks-bricks-2 = run `cargo run --release --bin make-assets`
lesson7-checks-zero-height-map-changes-nothing-1 = the sphere asset has uvs
lesson7-checks-zero-height-map-changes-nothing-2 = sphere.obj, an all-black height map (h = 0), kn = 0.2, 64×64; true displacement of level 1
lesson7-checks-zero-height-map-changes-nothing-3 = largest colour difference 0, largest shading-point move 0, largest vertex move 0
lesson7-checks-zero-height-map-changes-nothing-4 = colour { $colour }, shading point { $shader_move }, vertex { $moved }
lesson7-checks-zero-height-map-changes-nothing-5 = with h = 0 nothing may move: look for an offset that does not vanish with h — heights centred as h − 0.5, kn added instead of multiplied, or the point moved by kn·n alone
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-1 = { $what } { $v2 }
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-2 = { $what } { $v2 } (error { $error })
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-3 = h taken as the raw 0–255 value where the scale expects 0–1 (7.5)
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-4 = h off by √3: the tutor's h is |RGB|/√3, the course's |RGB| on 0–255 (7.5)
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-5 = the shading point did not move: p' = p + kn·n·h (7.1) must be the point that is lit
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-6 = on the { $what } scale p' − p is { $ratio } times kn·h·n: p' = p + kn·n·h(u, v) (7.1), h read at the fragment's uv
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-7 = grey texel 128, n = (1, 2, 2)/3; tutor: h = |RGB|/√3 = 0.502, kn = 0.2; course: h = |RGB| on 0–255 = 221.7, kn = 0.1
lesson7-checks-shading-point-moves-along-n-by-kn-times-h-8 = p' − p = kn·h·n, |p' − p|: { $v1 } (relative error ≤ 1e-4)
lesson7-checks-displacement-uses-the-unperturbed-normal-1 = displaced along the perturbed normal instead of the unperturbed one: (7.1) moves p along the interpolated n; the bump normal n' is only for the lighting (7.2)
lesson7-checks-displacement-uses-the-unperturbed-normal-2 = p' − p must point along the interpolated, unperturbed normal n (7.1)
lesson7-checks-displacement-uses-the-unperturbed-normal-3 = a ramp height map (h = u), n = (0, 0.6, 0.8), kn = 0.2
lesson7-checks-displacement-uses-the-unperturbed-normal-4 = p' − p within 0.01° of n, while n' is tilted more than 5° from n
lesson7-checks-displacement-uses-the-unperturbed-normal-5 = p' − p is { $off_n }° from n and { $off_bumped }° from n'; n' is tilted { $tilt }°
lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-1 = the torus asset has uvs
lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-2 = moved the vertex but not along its normal (along the position vector, or a recomputed normal?): v' = v + kn·h(uv)·n with the vertex's own n (7.3)
lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-3 = h taken as the raw 0–255 value where the scale expects 0–1: no vertex may move further than kn (7.5)
lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-4 = moved along n by the wrong amount: kn·h(uv) with h on the tutor's 0–1 scale, read at the vertex's uv (7.3) (7.5)
lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-5 = torus.obj subdivided once ({ $v1 } vertices), bricks height map, kn = 0.05, seams split
lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-6 = |v' − v − kn·h(uv)·n| ≤ 1e-6 for every vertex, and no move beyond kn (h ≤ 1)
lesson7-checks-displaced-vertices-move-by-exactly-kn-h-along-their-normals-7 = largest error { $max_err }, largest angle to n { $max_angle }°, largest move { $max_move }
lesson7-checks-subdivision-keeps-the-mesh-watertight-1 = octahedron, level { $level }
lesson7-checks-subdivision-keeps-the-mesh-watertight-2 = V' = V + E = { $v1 }, T' = 4T = { $v2 }, every edge shared by two triangles, V − E + T = 2
lesson7-checks-subdivision-keeps-the-mesh-watertight-3 = V' = { $v2 }, T' = { $t2 }, { $open } open and { $over_shared } over-shared of { $e2 } edges, V − E + T = { $euler }
lesson7-checks-subdivision-keeps-the-mesh-watertight-4 = a midpoint made per triangle instead of per edge: the two triangles on an edge must share ONE new vertex, or the edge splits in two and a crack opens
lesson7-checks-subdivision-keeps-the-mesh-watertight-5 = octahedron at levels 1–3; sphere.obj (uv seams welded by position) at level 1
lesson7-checks-subdivision-keeps-the-mesh-watertight-6 = V' = V + E at every level, every edge shared by exactly two triangles
lesson7-checks-subdivision-keeps-the-mesh-watertight-7 = octahedron V { $v1 }; sphere V { $v2 } + E { $e } = { $v4 }, { $shared_by_two } of { $edges } welded edges shared by two
lesson7-checks-subdivision-keeps-the-mesh-watertight-8 = on the sphere, seam copies have the same position but different uvs: a watertight split gives seam edges coinciding midpoints
lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-1 = normals averaged but not renormalized: |(n_a + n_b)/2| = cos(θ/2) < 1, which darkens the diffuse term at every midpoint (7.4)
lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-2 = the midpoint's uv and position are the averages of the edge's two ends (7.4)
lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-3 = sphere.obj subdivided once: { $v1 } midpoints
lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-4 = |n_m| = 1, n_m = normalize(n_a + n_b), uv_m and m the averages (errors < 1e-5)
lesson7-checks-midpoints-have-unit-normals-and-averaged-uvs-5 = smallest |n_m| { $min_len }, errors: normal { $n_err }, uv { $uv_err }, position { $p_err }
lesson7-checks-subdivision-alone-keeps-the-silhouette-1 = sphere.obj at 96×96 ({ $v1 } pixels covered), as loaded and subdivided twice
lesson7-checks-subdivision-alone-keeps-the-silhouette-2 = at most 2 pixels of coverage differ (rounding at the outline)
lesson7-checks-subdivision-alone-keeps-the-silhouette-3 = { $gained } gained, { $lost } lost
lesson7-checks-subdivision-alone-keeps-the-silhouette-4 = midpoints pushed out (normalized onto the sphere, or moved along their normals): subdivision alone must keep each midpoint on its flat edge; the moving is (7.3)'s job
lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-1 = the sphere asset has uvs
lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-2 = the displacement shader changed which triangle won a pixel: p' may only feed the lighting (7.2); coverage and depth come from the vertices
lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-3 = true displacement grew the outline too little: were the vertices moved (7.3), and by kn·h with h in [0, 1]?
lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-4 = true displacement moved the outline too far (or inward): kn·h(uv) along the outward normal, h on the 0–1 scale (7.5)
lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-5 = sphere.obj with the bricks height map, kn = 0.08, 96×96 ({ $area } pixels covered)
lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-6 = shader: 0 pixels change owner; true (level 2): { $low } to { $high } pixels gained, ≤ 2 lost
lesson7-checks-shader-keeps-the-silhouette-but-true-displacement-changes-it-7 = shader: { $ids_differ } pixels changed owner; true: { $gained } gained, { $lost } lost
lesson7-checks-seam-copies-move-together-so-no-crack-opens-1 = the sphere asset has uvs
lesson7-checks-seam-copies-move-together-so-no-crack-opens-2 = sphere.obj subdivided once, height h = u (0 on one side of the seam, 1 on the other), kn = 0.1
lesson7-checks-seam-copies-move-together-so-no-crack-opens-3 = split: a crack near kn = { $kn }; shared: no wider than before ({ $before }), every welded edge shared by two
lesson7-checks-seam-copies-move-together-so-no-crack-opens-4 = split: crack { $split }; shared: { $shared }, { $v3 } open edges
lesson7-checks-seam-copies-move-together-so-no-crack-opens-5 = each copy of a seam vertex sampled its own uv and moved alone: give the copies at one position one move (their mean), or the surface tears along the seam
lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-1 = a frame
lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-2 = see src/games101.rs
lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-3 = sphere.obj with the bricks height map at 96×96: the lesson's course-scale shader and games101::render(displacement)
lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-4 = no pixel differs by more than 1/255, the same triangles win
lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-5 = { $differ } pixels differ, { $ids } pixels won by another triangle
lesson7-checks-course-constants-reproduce-the-games101-displacement-shader-6 = the course's scale drifted from src/games101.rs: h = |RGB|·255 of the nearest texel, dU = kh·kn·Δh, the frame course_tbn(n), p' = p + kn·n·h
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-1 = the plane asset has uvs
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-2 = uv derivatives
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-3 = degenerate uvs
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-4 = plane.obj's uvs
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-5 = plane.obj (2 units across, u along +x), height h = u, kn = 0.1: the bump normal at its centre against the normal of the truly displaced plane
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-6 = within 0.2° of each other
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-7 = { $angle }° apart; displaced surface tilted { $v2 }°, bump normal { $v3 }°
lesson7-checks-bump-normal-matches-the-truly-displaced-surface-8 = the bump slope is rise over run (7.6): kn·Δh divided by the surface length of one texel, |∂p/∂u|/W — not the course's fixed kh = 0.2 (or the true displacement did not move the plane's vertices along n by kn·h)
lesson7-practice-task-displaced_point = (7.1) the shading point moved by the height: p' = p + kn·n·h(u, v), along the surface normal n (n_bumped is what the point is lit with, not where it moves)
lesson7-practice-start = One line: p + kn * h * n. The function is given both normals because the shader has both at hand; the point moves along the interpolated surface normal n, and is then lit with n_bumped.
lesson7-practice-picture-caption = The lesson's model and height map with the course's displacement shader: Blinn-Phong at your displaced point with the bumped normal.
lesson7-practice-zero_height_leaves_the_point_where_it_is-about = (7.1) h = 0 gives p' = p exactly, with kn = 0.1 and with kn = 0.35
lesson7-practice-point_moves_along_n_by_kn_times_h-about = (7.1) p = (1, 2, 3), n = normalize(1, 1, 0): kn = 0.1, h = 2.5 give p' = p + 0.25·n and kn = 0.4, h = 1.5 give p + 0.6·n, whatever n_bumped is
lesson7-practice-move_is_kn_h_long_at_the_course_scale-about = (7.1) with heights up to 441 as in the course, |p' − p| = kn·h along n at five points, for the course's kn = 0.1 and for kn = 0.02 and 0.25
lesson7-practice-hint-1 = the displacement uses the perturbed normal: move p along the surface normal n (interpolated, unperturbed) — n_bumped is only for lighting the moved point (7.1)
lesson7-practice-hint-2 = kn is missing: p' = p + kn·n·h; without it the point jumps h units (the course's heights go up to 441)
lesson7-practice-hint-3 = h is missing: p' = p + kn·n·h(u, v), the move is proportional to the height
lesson7-practice-hint-4 = moved against n: p' = p + kn·n·h goes outward for a positive height
lesson7-practice-hint-5 = returned the offset, not the moved point: p' = p + kn·n·h
lesson7-practice-hint-6 = kh does not belong here: kh·kn scales the bump slopes (6.2); the displacement is kn·h (7.1)
lesson7-practice-hint-7 = kn is fixed to 0.1, the course's value: use the kn passed in, p' = p + kn·n·h
lesson7-practice-hint-8 = kh took kn's place: kh = 0.2 scales the height differences of the bump (6.2); the point moves by kn·h (7.1)
lesson7-practice-hint-9 = the height was divided by 255: h is used as the course reads it, the norm of the texel's colour in 0 … 255 units (up to 441)
lesson7-practice-hint-10 = p' = p + kn·n·h(u, v) along the unperturbed n (7.1): here kn·h = { $v1 } and the move kn·h·n = { $v2 }
lesson7-practice-compare-1 = displaced_point(p = { $v1 }, n = { $v2 }, n_bumped = { $v3 }, kn = { $kn }, h = { $h })
lesson7-practice-compare-2 = { $v1 } ± { $tol }
lesson7-practice-zero-height-leaves-the-point-where-it-is-1 = displaced_point(p = { $v1 }, n, n_bumped, kn = { $kn }, h = 0)
lesson7-practice-picture-1 = lesson 7's displacement
lesson7-label-level = level
lesson7-label-model = model
lesson7-label-tutor = tutor
lesson7-label-course = course
