lesson6-title = Bump mapping with the TBN matrix
lesson6-formula-6_1-meaning = The height is the length of the nearest texel's colour, as the course reads it: 0 for black, 255·√3 ≈ 441.7 for white.
lesson6-formula-6_2-meaning = How much the height rises one texel further along u and along v (W × H: the map's size in texels; h is the height), scaled by kh·kn = 0.2·0.1 = 0.02.
lesson6-formula-6_3-meaning = In the tangent frame the bumped normal leans away from the uphill side; TBN, with t, b, n as its columns, takes it to view space.
lesson6-formula-6_4-meaning = The course's frame from the normal alone: it knows nothing of the uv layout, depends on the camera, and divides by zero where x = z = 0 (tutor then uses t = +x).
lesson6-formula-6_5-meaning = The course's t is a tangent only where y = 0; it tilts out of the surface by twice the view-space latitude (up to 45°), and at 45° it lies on n, b = 0 and the bumps vanish. A minus sign on its middle component would fix that.
lesson6-formula-6_6-meaning = t and b are the directions in which u and v grow on the surface (∂p/∂u, ∂p/∂v), from a triangle's edges e1, e2 and their uv differences; each vertex sums those of its triangles.
lesson6-formula-6_7-meaning = Gram-Schmidt against the vertex normal; the sign keeps mirrored uvs mirrored. The vertex t goes to view space with the model-view matrix, is interpolated, and this is repeated per pixel.
lesson6-summary = Bump mapping makes a smooth surface look rough without moving it: a height map h(u, v) says how the surface would rise, its differences along u and v say which way it would lean, and the normal is tilted that way before shading. The tilt is written in a tangent frame — t along u, b along v, n out of the surface — and the matrix TBN = [t b n] takes it to view space. The course builds t from the normal alone, a shortcut: it ignores the uv layout, so bumps come out turned against the texture, it is not even perpendicular to n away from the equator, and it divides by zero where x = z = 0. This lesson follows the course's steps exactly (kh = 0.2, kn = 0.1, h = |RGB| on the 0–255 scale) and then builds the frame properly from each triangle's uv derivatives, showing both side by side.
lesson6-step-1 = Rasterize the model as in lessons 1–3: per pixel the view-space position p, the normal n, the uv and — for the uv frame — the vertex tangent (t, w), all interpolated perspective-correctly.
lesson6-step-2 = (6.1) Read the height at uv, one texel to the right (u + 1/W) and one texel up (v + 1/H), W × H the map's size.
lesson6-step-3 = (6.2) dU and dV: the rises, times kh·kn.
lesson6-step-4 = Build a tangent frame: the course's from n alone (6.4), or the one from the uv layout — per triangle (6.6), summed at each vertex, orthonormalized (6.7), carried to view space with the model-view matrix, interpolated and orthonormalized again per pixel.
lesson6-step-5 = (6.3) n' = normalize(TBN·(−dU, −dV, 1)), TBN with t, b, n as its columns.
lesson6-step-6 = Shade with n' instead of n (Blinn-Phong, lesson 4). The surface does not move: the outline stays smooth (moving it is lesson 7).
lesson6-look-1 = Height map: flat regions (brick faces, mortar) give dU = dV = 0 and leave n alone; only the slopes between them tilt the normal.
lesson6-look-2 = Normals: the bumped pictures differ from the smooth one only where the map has slopes; the uv frame leans a vertical mortar edge (h changes along u) sideways, the course's frame leans it up or down — turned by about 90°.
lesson6-look-3 = Frames: the course's t (red) follows the view-space meridian and leans out of the surface toward n; the uv frame's t runs where u grows, along the rows of bricks.
lesson6-look-4 = Bands at view-space latitude ±45° (|n_y| = 0.707): the course's t = ±n and b = 0 there, so the bumps disappear in its pictures — bright in the middle panel of the angle figure, outlined in the zoom.
lesson6-look-5 = x = z = 0 (n = ±y in view space): on a sphere seen in perspective it sits at the top and bottom of the outline or just behind it; the cyan marks show where the course divides by almost zero.

# mod.rs
lesson6-mod-run-1 = lesson 6 (bump mapping)
lesson6-mod-run-2 = --texture could not be read
lesson6-mod-run-3 = { $v1 } ({ $v2 } triangles, { $v3 } visible pixels at { $v4 }×{ $v5 })
lesson6-mod-run-4 = height map
lesson6-mod-run-5 = { $width }×{ $height } texels, h = |RGB| from { $v3 } to { $v4 } (0–255 scale)
lesson6-mod-run-6 = kh, kn, kh·kn
lesson6-mod-run-7 = from --texture
lesson6-mod-run-8 = the course's vertex colour (148, 121, 92)/255
lesson6-mod-run-9 = triangles with degenerate uvs (no tangent)
lesson6-mod-run-10 = probe pixel (x, y up)
lesson6-mod-run-11 = ({ $px }, { $py }), uv ({ $u }, { $v }), h = { $h }
lesson6-mod-run-12 = probe dU, dV
lesson6-mod-run-13 = probe n (interpolated)
lesson6-mod-run-14 = probe course t, b
lesson6-mod-run-15 = probe uv-frame t, b
lesson6-mod-run-16 = probe n' (course, uv frame)
lesson6-mod-run-17 = probe angle(n' course, n' uv)
lesson6-mod-run-18 = { $name } t = { $v2 } b = { $v3 } n = { $v4 }
lesson6-mod-run-19 = The probe pixel ({ $px }, { $py }): both frames and the bumped normal
lesson6-mod-run-20 = uv frame
lesson6-mod-run-21 = course: t·n = { $v1 } (6.5: 2y·√(x²+z²) = { $v2 }), tilt out of the surface { $v3 }°, |b| = { $v4 }
lesson6-mod-run-22 = ln = (−dU, −dV, 1) = ({ $v1 }, { $v2 }, 1)
lesson6-mod-run-23 = n' = normalize(TBN·ln): course { $v1 }   uv frame { $v2 }
lesson6-mod-run-24 = no visible pixel faces the camera
lesson6-mod-run-25 = angle(t course, t uv) mean / max
lesson6-mod-run-26 = course t out of the surface mean / max
lesson6-mod-run-27 = angle(n' course, n' uv) mean / max
lesson6-mod-run-28 = pixels near x = z = 0 (√(x²+z²) < 0.1)
lesson6-label-model = model
lesson6-label-probe = probe
lesson6-label-course = course
# scene.rs
lesson6-scene-name-1 = course's frame (6.4)
lesson6-scene-name-2 = uv-derivative frame (6.6, 6.7)
# figures.rs
lesson6-figures-height-map-figure-1 = h = |RGB|
lesson6-figures-height-map-figure-2 = (6.1) h(u, v), 0–255 scale
lesson6-figures-height-map-figure-3 = (6.2) dU: h one texel right − h
lesson6-figures-height-map-figure-4 = (6.2) dV: h one texel up − h
lesson6-figures-height-map-figure-5 = The height map ({ $width }×{ $height } texels, shown at { $dw }×{ $dh }, nearest texel; u to the right, v up). Left: h(u, v) = |RGB| on the 0–255 scale, as the course reads it. Middle and right: the differences dU and dV of (6.2), kh·kn = { $v5 } times the height one texel further minus the height here; they are zero where the map is flat and large on slopes. The red ring is the probe pixel's uv.
lesson6-label-size = size
lesson6-figures-height-map-figure-6 = { $width }×{ $height } texels
lesson6-figures-height-map-figure-7 = h range
lesson6-figures-height-map-figure-8 = kh, kn, kh·kn
lesson6-figures-height-map-figure-9 = |dU|, |dV| max
lesson6-figures-height-map-figure-10 = The height map and its differences
lesson6-figures-differences-figure-1 = dU = { $v1 }·({ $h_u } − { $h0 }) = { $v4 }
lesson6-figures-differences-figure-2 = dV = { $v1 }·({ $h_v } − { $h0 }) = { $v4 }
lesson6-figures-differences-figure-3 = one square = one texel; u →, v ↑
lesson6-figures-differences-figure-4 = The texels around the probe's uv ({ $x }, { $y }), each a square (map { $width }×{ $height }). (6.2) steps one texel: u + 1/W is the next texel to the right (red), v + 1/H the next one up (green; v grows upward, image rows downward), W × H the map's size. The heights are written to three decimals, so 0.02 times their difference is the dU and dV written below it. Stepping by 1 instead of 1/W would clamp u to the map's edge and read a texel far away.
lesson6-figures-differences-figure-5 = texel of (u, v)
lesson6-figures-differences-figure-6 = column { $i }, row { $j }
lesson6-figures-differences-figure-7 = dU, dV
lesson6-figures-differences-figure-8 = Where dU and dV come from
lesson6-figures-normals-figure-1 = n, unperturbed
lesson6-figures-normals-figure-2 = n' in the course's frame
lesson6-figures-normals-figure-3 = n' in the uv frame
lesson6-figures-normals-figure-4 = colour = (n + 1)/2, view space:
lesson6-figures-normals-figure-5 = red x →, green y ↑, blue z to the eye
lesson6-figures-normals-figure-6 = white ring: the probe
lesson6-figures-normals-figure-7 = View-space normals as colours (n + 1)/2: red = x (right), green = y (up), blue = z (toward the eye). Left: the interpolated normal, smooth. Middle and right: (6.3) n' = normalize(TBN·(−dU, −dV, 1)), the same dU, dV in two frames. Where the map is flat n' = n (the brick faces carry a little noise); on its slopes n' leans. In the course's frame the lean is turned against the texture (see the frames figure) and vanishes along the bands where its t = ±n. White ring: the probe.
lesson6-figures-normals-figure-8 = visible pixels
lesson6-figures-normals-figure-9 = pixels where n' leans more than 5° from n (uv frame)
lesson6-figures-normals-figure-10 = Unperturbed and bumped normals
lesson6-figures-shading-figure-1 = Blinn-Phong with n
lesson6-figures-shading-figure-2 = with n', course's frame
lesson6-figures-shading-figure-3 = with n', uv frame
lesson6-figures-shading-figure-4 = kd from --texture
lesson6-figures-shading-figure-5 = kd = the course's (148, 121, 92)/255
lesson6-figures-shading-figure-6 = Blinn-Phong (lesson 4) with the course's material and two lights at its positions, and its eye (0, 0, 10), all used as view-space numbers as the course's framework does, exactly as lessons 4 and 7 shade; { $kd }. Only the normal changes between the panels — the surface does not move (that is lesson 7) — so the outline stays smooth. Compare how the brick edges catch the light: in the uv frame an edge facing up-left is lit from the upper lights; the course's frame turns each tilt by about 90° and loses it on its collapse bands.
lesson6-figures-shading-figure-7 = lights (view space)
lesson6-figures-shading-figure-8 = { $v1 } and { $v2 }, I = { $v3 }
lesson6-figures-shading-figure-9 = ka, ks, p
lesson6-figures-shading-figure-10 = Plain and bumped shading
# frames.rs
lesson6-frames-frames-figure-1 = t red, b green, n blue
lesson6-frames-frames-figure-2 = view-space vectors, projected
lesson6-frames-frames-figure-3 = (6.4) the course's frame, from n alone
lesson6-frames-frames-figure-4 = (6.6, 6.7) the frame from the uvs
lesson6-frames-frames-figure-5 = Tangent frames at every { $spacing }th pixel (and, larger with a ring, at the probe). Each arrow is a view-space vector of length ≈ { $len } px at its depth, drawn from the point to the projection of point + vector, so vectors toward the eye look short. Left: the course's t (red) points along the view-space meridian and leans out of the surface toward n, by twice the latitude (6.5); at 45° it lies on n and b (green) shrinks to nothing. Right: t follows the direction in which u grows, b where v grows, both in the surface, n normal to it — so dU tilts the normal along the texture's u.
lesson6-frames-frames-figure-6 = triad spacing
lesson6-frames-frames-figure-7 = { $spacing } px
lesson6-frames-frames-figure-8 = arrow length
lesson6-frames-frames-figure-9 = ≈ { $len } px
lesson6-frames-frames-figure-10 = The two tangent frames
lesson6-frames-angle-figure-1 = x = z = 0 here: √(x²+z²) = { $v1 }
lesson6-frames-angle-figure-2 = nearest to x = z = 0: √(x²+z²) = { $v1 }
lesson6-frames-angle-figure-3 = angle(t course, t uv)
lesson6-frames-angle-figure-4 = (6.5) |course t out of the surface|
lesson6-frames-angle-figure-5 = angle(n' course, n' uv)
lesson6-frames-angle-figure-6 = Left: the angle between the course's t and the uv frame's t at each pixel, 0–180°. On the default sphere it is about 90° nearly everywhere: the course's t lies in the plane of n and the view-space y axis, while the uv t runs along the rows of the texture, so the course applies dU where dV belongs. (A faint curve there is the uv seam, where u = 0 meets u = 1 and each side sums its own triangles' tangents; at the sphere's pole the uv t turns around the pole.) Middle: |asin(t·n)| of the course's t, how far it leaves the tangent plane (6.5): 0 only where the view-space normal is horizontal (y = 0), 90° where |y| = 1/√2 (the bright bands: there t = ±n, b = 0, and both dU and dV are lost). Right: the angle between the two bumped normals: zero where the map is flat, large on its slopes. Cyan: normals within ~6° of x = z = 0 (√(x²+z²) < 0.1), where the course divides by ≈ 0; on a sphere seen in perspective that direction is at the very top and bottom of the outline or just behind it.
lesson6-frames-angle-figure-7 = angle(t course, t uv) mean / max
lesson6-frames-angle-figure-8 = course t out of the surface, mean / max
lesson6-frames-angle-figure-9 = pixels where the course frame collapses (|tilt| > 80°)
lesson6-frames-angle-figure-10 = angle(n' course, n' uv) mean / max
lesson6-frames-angle-figure-11 = pixels with √(x²+z²) < 0.1
lesson6-frames-angle-figure-12 = smallest √(x²+z²)
lesson6-frames-angle-figure-13 = { $v1 } at pixel { $v2 }
lesson6-frames-angle-figure-14 = Where the two frames differ
lesson6-frames-collapse-zoom-figure-1 = n', course's frame: the band t ≈ +n
lesson6-frames-collapse-zoom-figure-2 = n', uv frame: same pixels
lesson6-frames-collapse-zoom-figure-3 = Pixels { $x0 }–{ $x1 } × { $y0 }–{ $y1 } (screen, y up) of the normals figure, each shown as a { $zoom }×{ $zoom } square. The white outline is the band where the course's t leans more than 80° out of the surface (6.5). Inside it TBN·ln ≈ (1 − dU)·n − dV·b with b ≈ 0: the tilt is lost, so mortar edges fade (or, where dU > 1, the normal flips); the uv frame (right) keeps them.
lesson6-frames-collapse-zoom-figure-4 = pixels in the band (tilt > +80°)
lesson6-frames-collapse-zoom-figure-5 = Where the course's frame collapses
lesson6-label-degrees = degrees
# checks.rs
lesson6-checks-height_is_the_length_of_rgb_on_the_0_255_scale-about = (6.1) h = |RGB| with channels 0–255: white is 255·√3 ≈ 441.7
lesson6-checks-flat_height_map_leaves_the_normal_unchanged-about = (6.2), (6.3) dU = dV = 0 on a constant map, so n' = n in either frame
lesson6-checks-known_slope_gives_a_known_normal-about = (6.2), (6.3) a linear ramp of 2 grey levels per texel gives dU = 0.02·2√3 and n' by hand
lesson6-checks-tbn_maps_ln_with_columns_not_rows-about = (6.3) TBN·ln = −dU·t − dV·b + n, which the transposed matrix gets wrong
lesson6-checks-tbn_columns_are_orthogonal_and_n_has_unit_length-about = (6.6), (6.7) the uv frame is orthonormal; (6.4) the course's b = n × t
lesson6-checks-course_t_is_not_perpendicular_to_n_off_the_equator-about = (6.5) the course's t has t·n = 2y·√(x²+z²): it is a tangent only where y = 0
lesson6-checks-no_nan_where_x_and_z_are_zero-about = (6.4) the course's frame and the bumped normal stay finite at n = ±y
lesson6-checks-uv_tangent_points_where_u_grows-about = (6.6) on plane.obj (u along +x, v along −z) every vertex has t = +x and b = −z
lesson6-checks-tangent_goes_to_view_space_with_the_model_view_matrix-about = under a non-uniform scale, M·t stays perpendicular to the normal's M⁻ᵀ·n
lesson6-checks-bumped_normals_are_finite_unit_vectors_on_the_sphere-about = (6.3) every bumped normal of the rendered sphere, in both frames, has length 1
lesson6-checks-height-is-the-length-of-rgb-on-the-0-255-scale-1 = h is the length of the texel's (R, G, B) on the 0–255 scale: √(R²+G²+B²). 0.577·441.7 = 255 means the mean was taken; a value near 1.7 means the 0–1 scale (×255 missing)
lesson6-checks-height-is-the-length-of-rgb-on-the-0-255-scale-2 = texel (255, 255, 255)
lesson6-checks-height-is-the-length-of-rgb-on-the-0-255-scale-3 = texel (200, 100, 50)
lesson6-checks-flat-height-map-leaves-the-normal-unchanged-1 = uv { $uv }, { $v2 }: dU = { $d_u }, dV = { $d_v }, n' = { $v5 }
lesson6-checks-flat-height-map-leaves-the-normal-unchanged-2 = a 16×16 map of grey 128, n = { $v1 }, four uvs including the edges, both frames
lesson6-checks-flat-height-map-leaves-the-normal-unchanged-3 = dU = dV = 0 and n' = n
lesson6-checks-flat-height-map-leaves-the-normal-unchanged-4 = largest |n' − n| or |dU|, |dV| = { $v1 } ({ $v2 })
lesson6-checks-flat-height-map-leaves-the-normal-unchanged-5 = dU and dV must subtract h(u, v) and so vanish on a flat map; then TBN·(0, 0, 1) is TBN's third column, which must be n itself (not t or b)
lesson6-checks-known-slope-gives-a-known-normal-1 = dU = kh·kn·(h(u + 1/W, v) − h(u, v)) = 0.02·2√3 = { $step }; stepping by 1 instead of 1/W, h(u + 1, v) clamps to the last column and gives dU = { $wrong_step }. ln = (−dU, −dV, 1): the normal leans away from the uphill side, so with t = +x, b = +y it is (−{ $step2 }, 0, 1) normalized (without normalizing, n'.z stays 1)
lesson6-checks-known-slope-gives-a-known-normal-2 = u ramp: dU at texel 10
lesson6-checks-known-slope-gives-a-known-normal-3 = u ramp: dV (rows are equal)
lesson6-checks-known-slope-gives-a-known-normal-4 = v ramp: dV at row 43 (v grows upward)
lesson6-checks-known-slope-gives-a-known-normal-5 = v runs bottom to top, so h(u, v + 1/H) is the texel one row UP (row − 1); a negative dV means the rows were read top-down
lesson6-checks-known-slope-gives-a-known-normal-6 = v ramp: dU (columns are equal)
lesson6-checks-known-slope-gives-a-known-normal-7 = u ramp: n'.x, n' = { $v1 }
lesson6-checks-known-slope-gives-a-known-normal-8 = u ramp: n'.z, n' = { $v1 }
lesson6-checks-known-slope-gives-a-known-normal-9 = v ramp: n'.y, n' = { $v1 }
lesson6-checks-tbn-maps-ln-with-columns-not-rows-1 = t = { $v1 }, b = { $v2 }, n = { $v3 }, dU = { $d_u }, dV = { $d_v }
lesson6-checks-tbn-maps-ln-with-columns-not-rows-2 = TBN filled as rows instead of columns (transposed): TBN = Mat3::from_cols(t, b, n), so TBN·ln = −dU·t − dV·b + n = { $v1 }; the rows version gives { $v2 }
lesson6-checks-tbn-maps-ln-with-columns-not-rows-3 = a case where rows and columns differ
lesson6-checks-tbn-maps-ln-with-columns-not-rows-4 = columns { $v1 } vs rows { $v2 }
lesson6-checks-tbn-maps-ln-with-columns-not-rows-5 = this case must tell the two apart
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-1 = a triangle with uv area 0.98
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-2 = a tangent and bitangent
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-3 = triangle_tangents rejected a valid uv layout: the determinant is Δu1·Δv2 − Δu2·Δv1
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-4 = triangle { $p }, uvs { $uv }, vertex normal { $v3 }
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-5 = the course's frame at n = { $v1 }
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-6 = Gram-Schmidt: t' = normalize(t − (n·t)·n), then b' = ±n × t'; using the raw t and b of (6.6) leaves them skewed wherever the uvs are sheared
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-7 = forgot to normalize: t' and n must be unit vectors, and b' = n × t' then is one too
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-8 = t' along the raw t, n' = n
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-9 = orthonormalize t against n, not n against t: the normal must not move
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-10 = the course's b = n × t (in that order); t × n points the other way
lesson6-checks-tbn-columns-are-orthogonal-and-n-has-unit-length-11 = b = n × t is perpendicular to both n and t
lesson6-checks-course-t-is-not-perpendicular-to-n-off-the-equator-1 = the course's t = (x·y/s, s, z·y/s), s = √(x²+z²), as the assignment writes it: a unit vector with t·n = 2y·s, so it is a tangent only at y = 0 and equals n at y = 1/√2 (a minus sign on its middle component would make t·n = 0)
lesson6-checks-course-t-is-not-perpendicular-to-n-off-the-equator-2 = for a unit n the course's t has length 1; normalize n first
lesson6-checks-no-nan-where-x-and-z-are-zero-1 = the frame is finite but n' is not a unit vector: forgot to normalize TBN·ln
lesson6-checks-no-nan-where-x-and-z-are-zero-2 = NaN at the poles: √(x²+z²) = 0 there and x·y/0 is NaN; guard the division (tutor's course_tbn uses t = +x where x = z = 0)
lesson6-checks-no-nan-where-x-and-z-are-zero-3 = n = { $n }, dU = 0.3, dV = −0.2
lesson6-checks-no-nan-where-x-and-z-are-zero-4 = a finite frame and a unit n'
lesson6-checks-no-nan-where-x-and-z-are-zero-5 = the sphere loads
lesson6-checks-no-nan-where-x-and-z-are-zero-6 = the tutor's assets must be in place
lesson6-checks-no-nan-where-x-and-z-are-zero-7 = assets/sphere.obj: the uv frame at all 1223 vertices, the poles included
lesson6-checks-no-nan-where-x-and-z-are-zero-8 = finite unit tangents
lesson6-checks-no-nan-where-x-and-z-are-zero-9 = { $bad } bad; at the north pole's first vertex t = { $v2 }, w = { $w }
lesson6-checks-no-nan-where-x-and-z-are-zero-10 = a vertex whose summed tangent is zero or parallel to n needs a fallback (any unit vector ⊥ n) instead of normalize(0) = NaN
lesson6-checks-uv-tangent-points-where-u-grows-1 = the plane loads
lesson6-checks-uv-tangent-points-where-u-grows-2 = the tutor's assets must be in place
lesson6-checks-uv-tangent-points-where-u-grows-3 = t must be ∂p/∂u: t = (Δv2·e1 − Δv1·e2)/det and b = (Δu1·e2 − Δu2·e1)/det with det = Δu1·Δv2 − Δu2·Δv1; swapping the two edges' uv differences, or dropping det's sign, turns or flips the frame
lesson6-checks-uv-tangent-points-where-u-grows-4 = plane.obj, 289 vertices: min over vertices of t·(+x)
lesson6-checks-uv-tangent-points-where-u-grows-5 = plane.obj: min over vertices of b·(−z), b = w·(n × t)
lesson6-checks-uv-tangent-points-where-u-grows-6 = the handedness w must make w·(n × t) point where v grows: on the plane n × t = y × x = −z, so w = +1
lesson6-checks-tangent-goes-to-view-space-with-the-model-view-matrix-1 = model-view = scale(3, 1, 1), t = { $v1 }, n = { $v2 }
lesson6-checks-tangent-goes-to-view-space-with-the-model-view-matrix-2 = a tangent is a difference of points, so it goes with M itself; with the normals' inverse transpose it would be { $v1 } and t·n = { $v2 }
lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-1 = sphere.obj and bricks_height.png load
lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-2 = the tutor's assets must be in place
lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-3 = the lesson's sphere with bricks_height.png at 96×96: { $count } bumped normals
lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-4 = all finite with |n'| = 1 ± 1e-5
lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-5 = largest ||n'| − 1| = { $v1 } (n' = { $v2 })
lesson6-checks-bumped-normals-are-finite-unit-vectors-on-the-sphere-6 = forgot to normalize: TBN·ln has length √(dU² + dV² + 1) in an orthonormal frame and anything in the course's
# practice.rs
lesson6-practice-task-tbn = (6.4) the course's frame from the unit normal n = (x, y, z): t = (x·y/√(x²+z²), √(x²+z²), z·y/√(x²+z²)), b = n × t, TBN with columns t, b, n — and t = (1, 0, 0) where x = z = 0
lesson6-practice-task-perturbed_normal = (6.3) n' = normalize(TBN · ln) with ln = (−dU, −dV, 1)
lesson6-practice-start = tbn: let s = (x·x + z·z).sqrt(); if s is 0 (the poles) use t = Vec3::X, else t = (x·y/s, s, z·y/s); b = n.cross(t); Mat3::from_cols(t, b, n) — columns, so TBN·(1, 0, 0) = t. perturbed_normal: (tbn * Vec3::new(-d_u, -d_v, 1.0)).normalize().
lesson6-practice-picture-caption = The lesson's model with the lesson's height map: your bumped normal n' at each pixel as the colour (n' + 1)/2.
lesson6-practice-tbn_has_t_b_n_as_its_columns-about = (6.4) for n = normalize(0.3, 0.5, 0.8) and normalize(−0.6, −0.3, 0.2), TBN·x = t, TBN·y = n × t and TBN·z = n
lesson6-practice-tbn_has_no_nan_where_x_and_z_are_zero-about = (6.4) at n = (0, ±1, 0), where √(x² + z²) = 0, the frame is finite with n as its third column
lesson6-practice-flat_heights_leave_the_normal_unchanged-about = (6.3) dU = dV = 0 give n' = n
lesson6-practice-known_slope_gives_a_known_normal-about = (6.3) in the frame [x y z], dU = 0.5, dV = −0.25 give normalize(−0.5, 0.25, 1); and the same in a tilted course frame
lesson6-practice-tbn-hint-1 = TBN filled as rows instead of columns: Mat3::from_cols(t, b, n) puts t, b, n in the columns, so that TBN·ln = ln.x·t + ln.y·b + ln.z·n; from_cols_array_2d also takes columns
lesson6-practice-tbn-hint-2 = b = t × n points the wrong way: the course uses b = n × t (6.4); the cross product is not commutative
lesson6-practice-tbn-hint-3 = b was normalized: the course's frame uses b = n × t as it is (t is not perpendicular to n, so |b| < 1)
lesson6-practice-tbn-hint-4 = the columns are in the wrong order: TBN = [t b n], the normal last, so ln = (0, 0, 1) maps to n
lesson6-practice-tbn-hint-5 = t and b are swapped: t comes first — dU (the u slope) goes with t
lesson6-practice-tbn-hint-6 = compute t from (6.4), b = n × t, and return Mat3::from_cols(t, b, n): here t = { $v1 }, b = { $v2 }
lesson6-practice-compare-tbn-1 = tbn(n = { $v1 })
lesson6-practice-tbn-has-no-nan-where-x-and-z-are-zero-1 = tbn(n = { $v1 })
lesson6-practice-tbn-has-no-nan-where-x-and-z-are-zero-2 = finite, third column n
lesson6-practice-tbn-has-no-nan-where-x-and-z-are-zero-3 = NaN at the pole: √(x² + z²) = 0 there and t divides by it — use t = (1, 0, 0) when it is 0 (any unit vector works; the course's code has NaN here)
lesson6-practice-normal-hint-1 = ln = (−dU, −dV, 1), with minus signs: the normal leans away from the uphill direction (6.3)
lesson6-practice-normal-hint-2 = not normalized: TBN·ln is longer than 1 on a slope; shading needs normalize(TBN·ln)
lesson6-practice-normal-hint-3 = dU and dV are swapped: dU goes with t (the first column), dV with b
lesson6-practice-normal-hint-4 = multiplied by the transpose of TBN (ln·TBN, or the frame as rows): it is TBN·ln = −dU·t − dV·b + n
lesson6-practice-normal-hint-5 = ln was not taken to the frame: n' = normalize(TBN·ln), ln is in tangent space
lesson6-practice-normal-hint-6 = the slopes were scaled by kh·kn again: dU and dV arrive with kh·kn already in them (6.2); use them as they are
lesson6-practice-normal-hint-7 = n' = normalize(TBN · (−dU, −dV, 1)) (6.3): here TBN·ln = { $v1 }
lesson6-practice-compare-normal-1 = perturbed_normal({ $what }, dU = { $d_u }, dV = { $d_v })
lesson6-practice-flat-heights-leave-the-normal-unchanged-1 = the course frame at n = { $v1 }
lesson6-practice-known-slope-gives-a-known-normal-1 = the frame [x y z]
lesson6-practice-known-slope-gives-a-known-normal-2 = the course frame at n = { $v1 }
lesson6-practice-picture-1 = lesson 6's bump mapping
