# Lesson 1: MVP transforms and the viewport matrix (lessons/lesson1_transforms/).
lesson1-title = MVP transforms and the viewport matrix
lesson1-formula-1_1-meaning = One chain of 4×4 matrices, applied right to left to (x, y, z, 1), takes a model point to homogeneous clip space.
lesson1-formula-1_2-meaning = The model matrix places the mesh in the world, right to left: T(−c) moves its centre c to the origin, S scales it, R turns it (the order the steps use); look-at translates by −eye so the camera sits at the origin, then rotates its right, up and backward axes onto x, y, z, so it looks down −z.
lesson1-formula-1_3-meaning = Move the box [l, r]×[b, t]×[−f, −n] (n, f > 0 are the near and far distances) to the origin, then scale it to [−1, 1]³: the near plane z = −n lands on −1, the far plane on +1.
lesson1-formula-1_4-meaning = Squish the frustum into the box: after the divide by w = −z, x and y shrink by n/(−z), the near and far planes stay where they are and the depths between move toward far.
lesson1-formula-1_5-meaning = Perspective is the squish followed by the orthographic box → cube; multiplied out it is OpenGL's closed-form glFrustum matrix.
lesson1-formula-1_6-meaning = The seed's viewport stretches NDC x, y ∈ [−1, 1] over [0, W]×[0, H] with y up and keeps z for the depth test; only writing the PNG flips rows, once.
lesson1-formula-1_7-meaning = Dividing by w = −z_view, the depth in front of the camera, is what makes far things small; it is not a matrix and comes after P, before the viewport.
lesson1-formula-1_8-meaning = The near plane's edges from the field of view and the aspect ratio, the l, r, b, t of (1.3) and (1.5); n is the near distance (> 0).
lesson1-formula-1_9-meaning = The course's slides write the squish with n and f as z coordinates (negative) and a last row (0, 0, 1, 0), and map near to +1. Put n = −near, f = −far into it: it is −1 times (1.4), which changes no point after the divide; its orthographic step flips z. So the two conventions differ only in the sign of NDC z (and of clip w): in the lecture's a larger z is nearer, OpenGL's smaller.
lesson1-formula-1_10-meaning = Normals are not points: a tangent t moves with M, and the normal must stay perpendicular to it, nᵀt = 0. With n' = (M⁻¹)ᵀn, n'ᵀ(Mt) = nᵀM⁻¹Mt = nᵀt = 0. For a rotation (M⁻¹)ᵀ = M; under a non-uniform scale, M itself would tilt the normal off the surface.
lesson1-summary = A mesh is a list of points in its own model space. To photograph it, every point goes through one chain of 4×4 matrices: the model matrix places it in the world; the view matrix moves the world so that the camera sits at the origin looking down −z; the projection matrix and the divide by w squash the view volume (a box, or for perspective a frustum) onto the cube [−1, 1]³ of normalized device coordinates; and the seed's viewport matrix stretches the cube's x and y over the W×H pixels, y up. Perspective is built the course's way: squish the frustum into a box (persp→ortho), then apply the orthographic box → cube, and the lesson checks the product against the closed form. The near plane goes to NDC z = −1 and the far plane to +1. Only writing the PNG flips y, in one place: row = H − 1 − floor(y).
lesson1-step-1 = Load the mesh and build the model matrix M = R_y(140°) · S · T(−centre): centre it, scale it into a sphere of radius 1, turn it (1.2).
lesson1-step-2 = Build the view matrix V = look_at(eye, target, up): translate by −eye, then rotate the camera's right, up and backward axes onto x, y, z (1.2).
lesson1-step-3 = Build the projection P = M_ortho · M_persp→ortho from the field of view, the aspect W/H, near and far: t = n·tan(fov_y/2), r = t·aspect (1.8), then (1.3, 1.4, 1.5). The lecture writes the same matrices with n, f as negative coordinates and near → +1 (1.9).
lesson1-step-4 = Move normals with the inverse transpose of the model-view matrix, not the matrix itself (1.10).
lesson1-step-5 = Multiply every vertex: p_clip = P · V · M · p (1.1), with w_c = −z_view.
lesson1-step-6 = Divide by w (1.7) to get NDC in the cube [−1, 1]³; anything outside the cube is off screen or clipped.
lesson1-step-7 = Apply the seed's viewport (1.6): screen pixels, y up, z kept for the depth test; the rasterizer works here.
lesson1-step-8 = Flip rows only when the image is written: row = H − 1 − floor(y) (1.6).
lesson1-look-1 = lesson1_spaces.png: the wireframe in world, view, NDC and screen space. In view space the camera is at the origin and the frustum lies along −z; in NDC the frustum has become the cube and the near part of the model has grown; the screen panel is the 2-D photo.
lesson1-look-2 = lesson1_frustum.png: the frustum from the side: the near plane at n, its top at t = n·tan(fov_y/2), the far plane at f; the ray from the eye through a vertex meets the near plane at y′ = n·y/(−z), and y′/t is the vertex's NDC y.
lesson1-look-3 = lesson1_ortho_vs_persp.png: the yellow bounding box keeps its parallel edges parallel in the orthographic frame and converges in the perspective one; its red nearest and farthest vertical edges have equal pixel lengths only in the orthographic frame.
lesson1-look-4 = lesson1_viewport.png: NDC (−1, −1) lands on pixel corner (0, 0) at the BOTTOM left and (1, 1) on (W, H) at the top right; screen y goes up, image rows go down.
lesson1-look-5 = lesson1_squish.png: the rays through the eye become parallel after the squish; the near and far slices stay put while the middle ones move toward far.
lesson1-look-6 = lesson1_depth.png: NDC z is a hyperbola in the distance; with near 0.1 the whole model is squeezed close to +1.
lesson1-look-7 = The printed matrices: P's last row is (0, 0, −1, 0), which copies −z_view into w; the viewport's translation sits in its last column.

# mod.rs: the key numbers and the printed blocks
lesson1-in-one-line = Every point goes through one chain of 4×4 matrices (model, view, projection), then the viewport matrix onto the pixels.
lesson1-number-model = model
lesson1-mod-key-numbers-1 = { $v1 } ({ $v2 } vertices, { $v3 } triangles)
lesson1-mod-key-numbers-2 = model bounding sphere (model space)
lesson1-mod-key-numbers-3 = centre { $v1 }, radius { $radius }
lesson1-number-image = image
lesson1-mod-key-numbers-4 = { $width }×{ $height } (aspect { $v3 })
lesson1-number-camera = camera
lesson1-mod-key-numbers-5 = eye { $v1 }, target { $v2 }, up { $v3 }
lesson1-number-frustum = frustum
lesson1-mod-key-numbers-6 = fov_y { $fov_y }°, near { $near }, far { $far }; near plane l={ $l } r={ $r } b={ $b } t={ $t }
lesson1-mod-key-numbers-7 = mesh NDC x range
lesson1-mod-key-numbers-8 = mesh NDC y range
lesson1-mod-key-numbers-9 = mesh NDC z range
lesson1-mod-key-numbers-10 = mesh w = −z_view range (depth in front of the camera)
lesson1-mod-key-numbers-12 = model origin → screen (x, y up)
lesson1-mod-key-numbers-13 = model origin → image (column, row)
lesson1-mod-key-numbers-15 = max |P − closed form|
lesson1-mod-blocks-1 = M = world_from_model = R_y({ $yaw }°) · S({ $k }) · T(−c), c = { $v3 }  (1.2)
lesson1-mod-blocks-2 = V = view_from_world = look_at(eye { $v1 }, target { $v2 }, up +y)  (1.2)
lesson1-mod-blocks-3 = P = clip_from_view = M_ortho · M_persp→ortho  (fov { $fov_y }°, aspect { $v2 }, near { $near }, far { $far })  (1.5)
lesson1-mod-blocks-5 = viewport = screen_from_ndc({ $width }, { $height })  (1.6)
lesson1-mod-blocks-6 = P · V · M = clip_from_model  (1.1)
lesson1-mod-blocks-13 = pixel     column { $v1 }, image row = { $h } − 1 − { $v3 } = { $v4 }
lesson1-mod-blocks-14 = One vertex (the frustum figure's, nearest the picture's upper-right corner) through the chain  (1.1)

# figures.rs: the spaces and the two projections
lesson1-figures-spaces-figure-1 = world: after M (the camera drawn)
lesson1-figures-spaces-figure-2 = view: after V, camera at the origin
lesson1-figures-spaces-figure-3 = NDC: after P and ÷w, the cube [−1, 1]³
lesson1-figures-spaces-figure-4 = screen: after the viewport, pixels
lesson1-figures-spaces-figure-5 = One model, four spaces
lesson1-figures-spaces-figure-6 = The same wireframe after each matrix of the chain (1.1). The 3-D panels are drawn by an outside observer, not by the camera: world space obliquely (x to the right, y up, z toward the lower left at half length); view space and NDC from the camera's right (the depth in front of the camera to the right, y up, x toward the reader, drawn to the lower left at half length), so that the camera looks to the right in both. World: the model placed by M, the camera at { $eye } (red dot) with its own small axes and its frustum (orange, near { $n }, far { $f }). View: V (1.2) moved the camera to the origin and turned it to look down −z: the frustum opens to the right, its near rectangle at z = −{ $n } between the camera and the far one at z = −{ $f }. NDC: P (1.3–1.5) and the divide (1.7) squeezed the frustum into the cube: the near rectangle became the near face z = −1 (orange, on the camera's side), the far one the far face z = +1, and the side of the model nearer the camera (left) is drawn larger than the far side, which the frustum's far end shrank most. Screen: the viewport (1.6) stretched x and y to { $w }×{ $h } pixels, y up; z is kept for the depth test. Axes: x red, y green, z blue.
lesson1-figures-spaces-figure-7 = NDC x range of the mesh
lesson1-figures-spaces-figure-8 = NDC y range of the mesh
lesson1-figures-spaces-figure-9 = NDC z range of the mesh
lesson1-figures-spaces-figure-10 = edges drawn
lesson1-figures-world-panel-1 = eye { $v1 }
lesson1-figures-world-panel-2 = world space, seen obliquely (z to the lower left)
lesson1-figures-world-panel-3 = orange: the camera's frustum; red dot: the eye
lesson1-figures-view-panel-1 = camera (0, 0, 0)
lesson1-figures-view-panel-2 = line of sight −z
lesson1-figures-view-panel-3 = near z = −{ $near }
lesson1-figures-view-panel-4 = far z = −{ $far }
lesson1-figures-view-panel-5 = view space, seen from the camera's right:
lesson1-figures-view-panel-6 = depth −z to the right, y up, x toward you
lesson1-figures-ndc-panel-1 = near face z = −1
lesson1-figures-ndc-panel-2 = far face z = +1
lesson1-figures-ndc-panel-3 = NDC, seen like view space: z to the right
lesson1-figures-ndc-panel-4 = (away from the camera), y up, x toward you
lesson1-figures-screen-panel-1 = x (px)
lesson1-figures-screen-panel-2 = y (px), up
lesson1-figures-screen-panel-3 = screen: z (NDC) kept for depth
lesson1-figures-annotated-render-1 = near edge
lesson1-figures-annotated-render-2 = far edge
lesson1-figures-annotated-render-3 = { $what } { $v2 } px, depth { $d }
lesson1-figures-annotated-render-4 = colour: view-space normal, (n + 1)/2 as RGB
lesson1-figures-annotated-render-5 = yellow: the model's bounding box
lesson1-figures-annotated-render-6 = red: its nearest and farthest vertical edges
lesson1-figures-projections-figure-1 = orthographic (1.3)
lesson1-figures-projections-figure-2 = orthographic: M_ortho only
lesson1-figures-projections-figure-3 = perspective (1.5)
lesson1-figures-projections-figure-4 = perspective: M_ortho · M_persp→ortho
lesson1-figures-projections-figure-5 = Orthographic versus perspective
lesson1-figures-projections-figure-6 = The rasterizer's frame of the same model from the same camera, shaded by the view-space normal ((n + 1)/2 as RGB), with the visible edges drawn over it. Left, the orthographic box [{ $l }, { $r }]×[{ $b }, { $t }] (the frustum's cross-section at the target, so the sizes match): the bounding box's parallel edges stay parallel and its nearest and farthest vertical edges (red) have the same length in pixels. Right, perspective: the squish (1.4) shrinks x and y by near/(−z), so the parallel edges converge and the nearer edge is drawn longer: x and y are divided by the depth. Beside each red edge are its length and its depth at the middle; their ratios differ, because the camera looks down on the box and sees each edge at another slant. The law is exact for a segment facing the camera: the numbers below give the pixels per unit of a small view-space y segment at the nearest and at the farthest vertex, and their ratio is the ratio of the two depths.
lesson1-figures-projections-figure-7 = perspective: px per unit at the nearest vertex (depth { $v1 })
lesson1-figures-projections-figure-8 = perspective: px per unit at the farthest vertex (depth { $v1 })
lesson1-figures-projections-figure-9 = perspective: near/far size ratio (= far depth / near depth)
lesson1-figures-projections-figure-10 = { $v1 } (depths: { $v2 })
lesson1-figures-projections-figure-11 = orthographic: px per unit, nearest / farthest

# figures_frustum.rs
lesson1-frustum-panel-4 = −z_view: the depth in front of the camera →
lesson1-frustum-panel-6 = near plane z = −{ $n }
lesson1-frustum-panel-7 = far plane z = −{ $f }
lesson1-label-vertex = vertex
lesson1-frustum-panel-9 = vertex: y = { $v }, depth −z = { $d }
lesson1-frustum-panel-13 = vertex: x = { $v }, depth −z = { $d }
lesson1-frustum-panel-16 = eye (0, 0, 0)
lesson1-frustum-panel-17 = side view (y–z), seen from +x
lesson1-frustum-panel-18 = x–z plane, seen from below (−y)
lesson1-frustum-frustum-figure-1 = the frustum from the side: t = n·tan(fov_y/2)
lesson1-frustum-frustum-figure-2 = from below: r = t·aspect
lesson1-frustum-frustum-figure-3 = View space, the camera at the origin looking down −z, cut along two planes through the line of sight (depth −z to the right). Left, the y–z plane: the frustum is the wedge of the field of view fov_y = { $fov }° between the near plane at distance n = { $n } (blue) and the far plane at f = { $f } (orange); the near plane's top edge is at t = n·tan(fov_y/2) = { $n }·tan { $half }° = { $t } (1.8). Right, the x–z plane: the near plane's right edge is r = t·aspect = { $t }·{ $aspect } = { $r } (aspect = W/H = { $w }/{ $h }). The pink vertex is the model's vertex nearest the picture's upper-right corner (the one the chain block below follows), at view-space x = { $x }, y = { $y }, depth −z = { $d }; the ray from the eye through it meets the near plane at y′ = n·y/(−z) = { $n }·{ $y }/{ $d } = { $yn } and x′ = { $n }·{ $x }/{ $d } = { $xn } (similar triangles: what the squish (1.4) and the divide (1.7) do to x and y). Divided by the near plane's half sizes, y′/t = { $yn }/{ $t } = { $ny } and x′/r = { $xn }/{ $r } = { $nx } are the vertex's NDC y and x: the near plane is the picture, [−r, r]×[−t, t] stretched onto [−1, 1]².
lesson1-frustum-frustum-figure-4 = The view frustum from the side: n, f, fov, t and r
lesson1-frustum-frustum-figure-7 = vertex (view space)
lesson1-frustum-frustum-figure-8 = on the near plane: x′, y′ = n·(x, y)/(−z)
lesson1-frustum-frustum-figure-9 = the chain's p_ndc x, y (1.7)

# figures_viewport.rs
lesson1-viewport-1 = screen x → (columns)
lesson1-viewport-2 = screen y ↑
lesson1-viewport-3 = (y = 0 at the
lesson1-viewport-3b = bottom)
lesson1-viewport-4 = image column →
lesson1-viewport-5 = image row ↓
lesson1-viewport-6 = (row 0 at the top)
lesson1-viewport-7 = highest vertex
lesson1-viewport-8 = y = { $v1 } from the bottom
lesson1-viewport-9 = row { $row } from the top
lesson1-viewport-10 = (1.6)  x = W/2 · (x_ndc + 1),   y = H/2 · (y_ndc + 1),   y up
lesson1-viewport-11 = image row = H − 1 − floor(y)  (the one flip, when the PNG is written)
lesson1-viewport-12 = highest vertex: screen ({ $v1 }, { $v2 }) → column { $col }, row = { $h } − 1 − { $v5 } = { $row }
lesson1-viewport-13 = colour: the view-space normal n as RGB, (n + 1)/2
lesson1-viewport-14 = The viewport: NDC to pixels, y up, and the one row flip
lesson1-viewport-15 = The rendered { $w }×{ $h } frame. The seed's viewport matrix (1.6) stretches NDC [−1, 1]² over [0, W]×[0, H]: red dots mark where the NDC corners and origin land, written as NDC → screen. Screen y grows upward from the bottom edge (green), as in the math; a PNG stores rows top-down (dashed pink). The two meet in one place only, row = H − 1 − floor(y), applied when the image is written; forgetting it, or applying it twice, draws the model upside down. The yellow ring is the vertex highest on screen: the largest y, so the smallest row. The frame is shaded by the view-space normal, (n + 1)/2 as RGB, as the last line under it says.
lesson1-viewport-16 = NDC (−1, −1) → screen
lesson1-viewport-17 = NDC (1, 1) → screen
lesson1-viewport-18 = highest vertex → screen
lesson1-viewport-19 = highest vertex → image (column, row)

# figures_depth.rs: the squish and the depth
lesson1-depth-side-panel-1 = view space: the frustum
lesson1-depth-side-panel-2 = distance −z →, y ↑
lesson1-depth-side-panel-3 = (1.4) squished and ÷w: a box
lesson1-depth-side-panel-4 = −z′ →, y′ ↑ (y stretched ×{ $stretch })
lesson1-label-eye = eye
lesson1-depth-side-panel-5 = (1.3) then the cube
lesson1-depth-side-panel-6 = z_ndc →, y_ndc ↑
lesson1-depth-side-panel-7 = orange: rays through the eye; faint: the model
lesson1-depth-side-panel-8 = orange: the same rays, now parallel
lesson1-depth-side-panel-9 = orange: the same rays
lesson1-depth-squish-figure-1 = view space (side)
lesson1-depth-squish-figure-2 = after M_persp→ortho and ÷w
lesson1-depth-squish-figure-3 = after M_ortho: NDC
lesson1-depth-squish-figure-4 = Perspective the course's way: squish the frustum, then the box to the cube
lesson1-depth-squish-figure-5 = Side views (the y–z plane; depth to the right, y up) of the frustum, the model (faint) and sample lines. Left: orange rays through the eye bound the frustum; coloured slices at equal distances from near { $n } to far { $fa }, labelled with their distance. Middle: M_persp→ortho (1.4) followed by the divide makes the rays parallel and the frustum a box; the near and far slices stay where they were, but the ones between are pushed toward the far plane (labels: their new −z′). Right: M_ortho (1.3) maps the box onto the square [−1, 1]²: near → −1, far → +1. The two steps together are M_persp (1.5).
lesson1-depth-squish-figure-6 = middle slice: distance
lesson1-depth-squish-figure-7 = middle slice after the squish: −z′
lesson1-depth-squish-figure-8 = { $v1 } (pushed toward far { $far })
lesson1-depth-squish-figure-9 = middle slice in NDC: z
lesson1-depth-squish-figure-10 = { $z } (not 0)
lesson1-depth-depth-panel-1 = distance d = −z_view →
lesson1-depth-depth-panel-2 = model: d ∈ [{ $v1 }, { $v2 }]
lesson1-depth-depth-panel-3 = = { $v1 }% of [−1, 1]
lesson1-depth-depth-panel-4 = near { $near } → −1
lesson1-depth-depth-panel-5 = far { $far } → +1
lesson1-depth-depth-panel-6 = NDC z against distance; blue: perspective, dashed: orthographic
lesson1-depth-depth-panel-7 = yellow band: the model's distances
lesson1-depth-depth-figure-1 = this lesson: near { $n }, far { $f }
lesson1-depth-depth-figure-2 = the lesson's camera
lesson1-depth-depth-figure-3 = the course's: near 0.1, far 50
lesson1-depth-depth-figure-4 = GAMES101's camera
lesson1-depth-depth-figure-5 = Near → −1, far → +1, and the uneven spread in between
lesson1-depth-depth-figure-6 = NDC z against the distance in front of the camera. Both projections send the near plane to −1 and the far plane to +1 (red dots). The orthographic z (dashed) is linear in the distance; the perspective z (blue) is (f+n)/(f−n) − 2fn/((f−n)·d), a hyperbola in d: most of [−1, 1] is spent just behind the near plane. The yellow band is the model's distance range [{ $d_min }, { $d_max }]: with this lesson's near and far it spans { $v3 }% of the depth range [−1, 1] (half the length of its z interval, as labelled); with the course's near 0.1 and far 50 it is squeezed into { $v4 }% near +1, which is why a tight near plane matters for depth precision.
lesson1-depth-depth-figure-7 = model distance range
lesson1-depth-depth-figure-9 = NDC z of the model, near { $n } far { $f }
lesson1-depth-depth-figure-10 = NDC z of the model, near 0.1 far 50

# checkpoints.rs
lesson1-check-look_at_puts_the_eye_at_the_origin_looking_down_minus_z-about = (1.2) V·eye = 0, V·target on −z, up stays up
lesson1-check-lecture_perspective_is_the_tutors_with_ndc_z_flipped-about = (1.9) fov 45°, aspect 1.5, near 0.1, far 50: P(lecture) = −diag(1, 1, −1, 1)·P to 1e-5; a near-plane point → z_ndc −1 here, +1 in the lecture; x, y the same; (1.8) t = 0.1·tan 22.5° = 0.0414214, r = 0.0621320
lesson1-check-a_vertex_lands_on_the_near_plane_at_its_ndc_times_t-about = (1.8, 1.4, 1.7) fov 45°, aspect 1.5, near 1.5: t = 0.621320, r = 0.931981; (0.4, 0.3, −2.5) meets the near plane at (0.24, 0.18) = (x_ndc·r, y_ndc·t)
lesson1-check-normal_matrix_keeps_normals_perpendicular_under_non_uniform_scale-about = normals go through the inverse transpose
lesson1-check-orthographic_maps_the_box_corners_onto_the_cube-about = (1.3) box corners → (±1, ±1, ±1), near → −1
lesson1-check-squish_keeps_near_and_far_planes_and_pushes_the_middle_back-about = (1.4) near and far stay, the middle moves toward far
lesson1-check-persp_to_ortho_then_ortho_equals_the_closed_form-about = (1.5) M_ortho · M_persp→ortho = glFrustum
lesson1-check-perspective_maps_near_and_far_corners_onto_the_cube-about = (1.5) the 8 frustum corners → (±1, ±1, ±1)
lesson1-check-points_inside_the_frustum_land_inside_the_cube-about = (1.5, 1.7) inside stays inside, outside stays outside
lesson1-check-viewport_matrix_is_the_seeds-about = (1.6) the seed's matrix, (−1,−1) → (0,0), (1,1) → (W,H)
lesson1-check-lessons_chain_agrees_with_the_rasterizers_vertex_stage-about = (1.1) the hand-followed chain = vertex_stage + prepare
lesson1-check-model_up_is_up_in_the_image-about = +y in the model is up in the PNG (no upside-down cow)
lesson1-check-describe-1 = l={ $l } r={ $r } b={ $b } t={ $t } near={ $near } far={ $far }
lesson1-check-look-at-puts-the-eye-at-the-origin-looking-down-minus-z-1 = look_at(eye { $v1 }, target { $v2 }, up +y)
lesson1-check-look-at-puts-the-eye-at-the-origin-looking-down-minus-z-2 = V·eye = (0, 0, 0); V·target = (0, 0, −{ $dist }); V·up has x = 0, y > 0; det R = 1
lesson1-check-look-at-puts-the-eye-at-the-origin-looking-down-minus-z-3 = V·eye = { $v1 }; V·target = { $v2 }; V·up = { $v3 }; det R = { $det }
lesson1-check-look-at-puts-the-eye-at-the-origin-looking-down-minus-z-4 = (1.2) look_at must translate by −eye FIRST and then rotate (R · T(−eye), in that order); the rows of R are the camera's right, up and −gaze. With +gaze as the third row the camera looks down +z and the model lands behind it; a left-handed cross product (up × gaze) mirrors x.
lesson1-check-normal-matrix-keeps-normals-perpendicular-under-non-uniform-scale-1 = M = S(4, 1, 0.5)·R_z(30°); the plane x + y = 0 with normal (1, 1, 0)/√2
lesson1-check-normal-matrix-keeps-normals-perpendicular-under-non-uniform-scale-2 = |cos(transformed normal, transformed tangent)| = 0 for both tangents
lesson1-check-normal-matrix-keeps-normals-perpendicular-under-non-uniform-scale-3 = { $good } with the inverse transpose (M·n would give { $naive })
lesson1-check-normal-matrix-keeps-normals-perpendicular-under-non-uniform-scale-4 = Normals are not points: under a non-uniform scale M·n tilts off the surface. Transform them with normal_matrix = (M⁻¹)ᵀ of the model-view matrix (its upper 3×3), then re-normalize.
lesson1-check-orthographic-maps-the-box-corners-onto-the-cube-1 = orthographic box { $v1 }
lesson1-check-orthographic-maps-the-box-corners-onto-the-cube-2 = corners → (±1, ±1, ±1) with the near face at z = −1; the box centre (−1, 1, −4.5) → (0, 0, 0)
lesson1-check-orthographic-maps-the-box-corners-onto-the-cube-3 = worst corner #{ $k } → { $v2 }; centre → { $v3 }; error { $err }
lesson1-check-orthographic-maps-the-box-corners-onto-the-cube-4 = (1.3) Translate the box centre to the origin FIRST, then scale by 2/(r−l), 2/(t−b), −2/(far−near). A z scale of +2/(far−near) sends near to +1 (GAMES101's sign); scaling before translating moves the centre by the scaled amount.
lesson1-check-squish-keeps-near-and-far-planes-and-pushes-the-middle-back-1 = M_persp→ortho(near 1, far 10), then ÷w, on (0.3, −0.2, −1), (4, 2, −10) and (0, 0, −5.5)
lesson1-check-squish-keeps-near-and-far-planes-and-pushes-the-middle-back-2 = (0.3, −0.2, −1) unchanged; (4, 2, −10) → (0.4, 0.2, −10); z = −5.5 → { $expected_mid } (toward far)
lesson1-check-squish-keeps-near-and-far-planes-and-pushes-the-middle-back-3 = (1.4) The squish is [[n,0,0,0],[0,n,0,0],[0,0,n+f,n·f],[0,0,−1,0]] (rows): x and y get n·x and n·y, w = −z, and the third row must keep z = −n and z = −f fixed after the divide. A sign slip in n·f or n+f moves the planes; forgetting w = −z skips the shrink of far things.
lesson1-check-persp-to-ortho-then-ortho-equals-the-closed-form-1 = the frusta { $v1 } and { $v2 }
lesson1-check-persp-to-ortho-then-ortho-equals-the-closed-form-2 = M_ortho · M_persp→ortho equal to the closed form entry by entry (|diff| < 1e-5)
lesson1-check-persp-to-ortho-then-ortho-equals-the-closed-form-3 = largest |diff| { $err } for { $v2 }; M_ortho · M_persp→ortho rows { $v3 }
lesson1-check-persp-to-ortho-then-ortho-equals-the-closed-form-4 = (1.5) The product must be ortho · persp→ortho (squish first, it is on the right). The reverse order, a z scale sign flip in the orthographic step, or n·f / n+f swapped in the squish all show up here; the closed form's third row is (0, 0, −(f+n)/(f−n), −2fn/(f−n)) and its last row (0, 0, −1, 0).
lesson1-check-perspective-maps-near-and-far-corners-onto-the-cube-1 = the 8 corners of the frusta { $v1 } and { $v2 }
lesson1-check-perspective-maps-near-and-far-corners-onto-the-cube-2 = each corner → (±1, ±1, ±1), near → z = −1, far → +1; e.g. corner #{ $k } → { $v2 }
lesson1-check-perspective-maps-near-and-far-corners-onto-the-cube-3 = worst: corner #{ $k } of { $v2 } → { $v3 } (error { $err })
lesson1-check-perspective-maps-near-and-far-corners-onto-the-cube-4 = Near must land on z = −1 and far on +1 (OpenGL's convention, used by the rasterizer's depth test). Near and far swapped means the orthographic z scale has the wrong sign; x or y off only for the off-centre frustum means the (r+l)/2 or (t+b)/2 translation is missing; all coordinates scaled means the divide by w (1.7) was skipped.
lesson1-check-points-inside-the-frustum-land-inside-the-cube-1 = { $inside }/{ $total_in } inside points in the cube, { $outside }/{ $total_out } outside points out of it
lesson1-check-points-inside-the-frustum-land-inside-the-cube-2 = { $inside }/{ $total_in } inside, { $outside }/{ $total_out } outside; first wrong: view { $v5 } → NDC { $v6 } (should be { $v7 })
lesson1-check-inside = inside
lesson1-check-outside = outside
lesson1-check-points-inside-the-frustum-land-inside-the-cube-3 = 1000 deterministic points inside and 1000 just outside the two test frusta
lesson1-check-points-inside-the-frustum-land-inside-the-cube-4 = { $total_in }/{ $total_in } inside points in [−1, 1]³, { $total_out }/{ $total_out } outside points out of it
lesson1-check-points-inside-the-frustum-land-inside-the-cube-5 = After P and the divide (1.7) the frustum must be exactly the cube. Points too deep or too shallow in z: near/far swapped or w ≠ −z; too wide in x only: the aspect ratio went to y instead of x; everything inside: the divide by w was skipped or done twice.
lesson1-check-viewport-matrix-is-the-seeds-1 = viewport(640, 480); NDC (−1, −1, 0.3), (1, 1, −0.2), (0.5, −0.25, 0.7)
lesson1-check-viewport-matrix-is-the-seeds-2 = rows [[320,0,0,320],[0,240,0,240],[0,0,1,0],[0,0,0,1]]; (−1,−1) → (0, 0), (1,1) → ({ $w }, { $h }), z kept; screen_from_ndc = the matrix
lesson1-check-viewport-matrix-is-the-seeds-3 = rows { $v1 }; (−1,−1,0.3) → { $v2 }; (1,1,−0.2) → { $v3 }; screen_from_ndc { $v4 } vs matrix { $v5 }
lesson1-check-viewport-matrix-is-the-seeds-4 = (1.6) The seed's matrix has W/2 and H/2 on the diagonal and W/2, H/2 in the LAST COLUMN (a translation; glam's from_cols takes columns, so it is the fourth array). (−1,−1) not at (0,0): the translation is missing or has the wrong sign; W and H swapped shows on this non-square image; −H/2 flips y here, which is the image's job, not the viewport's.
lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-1 = skipped: { $skip }
lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-2 = a triangle with M = R_z(20°)·S(1.5, 1, 1), camera at (0, 0, 3), { $w }×{ $h }
lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-3 = p_clip and p_screen equal; apex at { $v1 }
lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-4 = max |Δ p_clip| { $clip_err }, max |Δ p_screen| { $screen_err }; rasterizer's apex at { $theirs }
lesson1-check-lessons-chain-agrees-with-the-rasterizers-vertex-stage-5 = (1.1) The chain is P · V · M · p, right to left: clip_from_view * view_from_world * world_from_model. Multiplying left to right (M · V · P) or dividing by w before the projection gives other numbers; the divide (1.7) comes after P and before the viewport (1.6).
lesson1-check-model-up-is-up-in-the-image-1 = covered rows { $top }..{ $bottom }; { $top_n } px wide at row { $top }, { $bottom_n } px wide at row { $bottom }
lesson1-check-model-up-is-up-in-the-image-2 = no covered pixel in the image
lesson1-check-model-up-is-up-in-the-image-3 = an upright triangle (apex at model +y) rendered { $w }×{ $h }, camera at (0, 0, 3)
lesson1-check-model-up-is-up-in-the-image-4 = the apex (screen y { $y }) at the top, first covered row { $apex_row }..{ $v3 }; the base (y { $y2 }) at row { $base_row } ± 1; narrow at the top
lesson1-check-model-up-is-up-in-the-image-5 = This is the "upside-down cow" mistake: screen y is up (the viewport puts NDC y = +1 at y = H) but PNG rows go down, so the flip row = H − 1 − y must happen exactly once, when the image is written. Here it was forgotten, or done twice (e.g. a −H/2 in the viewport AND the flip in to_image).
lesson1-check-lecture-perspective-is-the-tutors-with-ndc-z-flipped-1 = fov_y 45°, aspect 1.5, near 0.1, far 50; the near-plane point (0.02, −0.01, −0.1)
lesson1-check-lecture-perspective-is-the-tutors-with-ndc-z-flipped-2 = t = 0.1·tan 22.5° = 0.0414214, r = 1.5·t = 0.0621320 (1.8); P(lecture) = −diag(1, 1, −1, 1)·P (±1e-5); NDC z −1 (tutor) and +1 (lecture), the same x and y
lesson1-check-lecture-perspective-is-the-tutors-with-ndc-z-flipped-3 = t = { $t }, r = { $r }; largest entry difference { $worst }; tutor NDC { $v4 }, lecture NDC { $v5 }
lesson1-check-lecture-perspective-is-the-tutors-with-ndc-z-flipped-4 = (1.9) the lecture's n, f are coordinates (n = −near); its squish is −1 times (1.4) and its orthographic step scales z by 2/(n − f) > 0
lesson1-check-a-vertex-lands-on-the-near-plane-at-its-ndc-times-t-1 = fov_y 45°, aspect 1.5, near 1.5, far 4.5; p_view = (0.4, 0.3, −2.5)
lesson1-check-a-vertex-lands-on-the-near-plane-at-its-ndc-times-t-2 = t = 0.621320, r = 0.931981; NDC x = 0.24/r = 0.257515, y = 0.18/t = 0.289706 (±1e-5)
lesson1-check-a-vertex-lands-on-the-near-plane-at-its-ndc-times-t-3 = t = { $t }, r = { $r }; NDC { $v3 }
lesson1-check-a-vertex-lands-on-the-near-plane-at-its-ndc-times-t-4 = (1.8) t = n·tan(fov_y/2), r = t·aspect; the projection must scale x by n/(r·(−z)) and y by n/(t·(−z)) (1.5), and the divide is by w = −z (1.7)

# mistakes.rs: the hints of the exercise
lesson1-mistake-upside-down = upside-down image: NDC y = +1 must go to screen y = H (screen y is up here); the one flip to image rows, row = H − 1 − y, happens when the PNG is written (viewport.rs image_row), so the viewport itself has +H/2, not −H/2
lesson1-mistake-viewport-hint-1 = the viewport matrix came out transposed: the translation (W/2, H/2, 0) belongs in the last column and the bottom row is (0, 0, 0, 1) — glam's from_cols_array_2d takes columns, so a matrix typed row by row into it comes out transposed
lesson1-mistake-viewport-hint-2 = the bottom row of the viewport matrix must be (0, 0, 0, 1), so that w stays 1; yours is { $v1 }
lesson1-mistake-viewport-hint-3 = the translation (W/2, H/2) is missing: NDC (0, 0) must land on the image centre, not the corner, or three quarters of the picture falls off the image
lesson1-mistake-viewport-hint-4 = W and H are swapped: x spans the width W, y the height H
lesson1-mistake-viewport-hint-5 = scaled by (W − 1)/2: NDC ±1 are the outer edges of the image, x = 0 and x = W, not the centres of the end pixels (the centres are at i + ½)
lesson1-mistake-viewport-hint-6 = the factor ½ is missing: NDC x runs over [−1, 1], a width of 2, so x_s = (x + 1)·W/2 spans [0, W]
lesson1-mistake-viewport-hint-7 = x_s = (x + 1)·W/2 and y_s = (y + 1)·H/2 (1.6): the first two rows should be { $v1 } and { $v2 }; yours are { $v3 } and { $v4 }
lesson1-mistake-viewport-hint-8 = yours maps it to [0.1, 50] as the course's framework does, which this tutor's depth test does not need
lesson1-mistake-viewport-hint-9 = yours maps it to [0, 1] (OpenGL's window depth), which this tutor's depth test does not need
lesson1-mistake-viewport-hint-10 = the third row is (0, 0, 1, 0)
lesson1-mistake-viewport-hint-11 = z must pass through unchanged: the depth test compares NDC z (−1 near, +1 far); { $why }; your third row is { $v2 }
lesson1-mistake-perspective-hint-1 = the projection came out transposed: glam's from_cols_array_2d takes columns, so a matrix typed row by row into it is the transpose of the one on paper — write the columns, or transpose it
lesson1-mistake-perspective-hint-2 = the product is the wrong way round: M_persp = M_ortho · M_persp→ortho, the squish first (a product applies right to left)
lesson1-mistake-perspective-hint-3 = w is 1 for every point, so the divide by w does nothing and there is no perspective: the bottom row of the squish persp→ortho must be (0, 0, −1, 0), giving w = −z (forcing w to 1 is the course framework's toVector4() trap)
lesson1-mistake-perspective-hint-4 = w = z_view, which is negative in front of the camera: the bottom row must be (0, 0, −1, 0) so that w = −z_view, the (positive) depth; with negative w the divide turns the image by 180° (the course's upside-down cow) and clipping (−w ≤ z ≤ w) throws everything away
lesson1-mistake-perspective-hint-5 = the bottom row, which makes w, must be (0, 0, −1, 0) so that w = −z_view; yours is { $v1 }
lesson1-mistake-perspective-hint-6 = the field of view went into tan in degrees: convert it with to_radians() first
lesson1-mistake-perspective-hint-7 = tan(fov) instead of tan(fov/2): t = near·tan(fov/2) is half the height of the near plane
lesson1-mistake-perspective-hint-8 = the aspect is inverted: the frustum is wider than high by W/H, r = t·aspect with aspect = W/H
lesson1-mistake-perspective-hint-9 = the aspect is not used: x is scaled like y, so a wide image is stretched sideways — r = t·aspect
lesson1-mistake-perspective-hint-10 = the field of view was taken as horizontal: it is vertical, t = near·tan(fov/2), then r = t·aspect
lesson1-mistake-perspective-hint-11 = the box is scaled by 1/(r − l) and 1/(t − b): the orthographic scale is 2/(r − l), 2/(t − b), since the cube [−1, 1] is 2 wide (1.3)
lesson1-mistake-perspective-hint-12 = upside-down image: the projection, like the viewport, keeps y up — NDC y = +1 is the top of the near plane (y scale +cot(fov/2)); the one flip to image rows happens when the PNG is written
lesson1-mistake-perspective-hint-13 = x and y come out negated, the image turned by 180°: the squish's diagonal is (near, near, …) with near the positive distance — the course's n on that diagonal is the (negative) z of the near plane
lesson1-mistake-perspective-hint-14 = x comes out negated, the image mirrored left to right: x is scaled by +near/r
lesson1-mistake-perspective-hint-15 = x or y is scaled wrong: the first two rows should be { $v1 } and { $v2 } (cot(fov/2)/aspect and cot(fov/2)); yours are { $v3 } and { $v4 }
lesson1-mistake-perspective-hint-16 = depth is reversed: near lands on NDC z = +1 and far on −1, so the depth test (smaller z wins) keeps the far side of the model. The box's z runs from −near to −far: z = −near must map to −1 — the course's framework maps near to +1, and swapping near and far does the same
lesson1-mistake-perspective-hint-17 = the squish's z row has the wrong signs: with near and far the positive distances it is (0, 0, near + far, near·far), so that z = −near and z = −far stay where they are
lesson1-mistake-perspective-hint-18 = the squish's near·far has the wrong sign: the course's −n·f is for n, f the (negative) z of the planes; with the positive distances the z row is (0, 0, near + far, +near·far)
lesson1-mistake-perspective-hint-19 = the orthographic part has no translation: M_ortho = scale · translate(−centre) moves the box's centre (0, 0, −(near + far)/2) to the origin before scaling it (1.3)
lesson1-mistake-perspective-hint-20 = the orthographic part scales before it translates: M_ortho = scale · translate(−centre), so the translation is applied first (a product applies right to left) (1.3)
lesson1-mistake-perspective-hint-21 = x, y and w are right but z is not: near should land on NDC z = −1 and far on +1, yours give { $v1 } and { $v2 }; the third row should be { $v3 }, yours is { $v4 }

# practice.rs: the exercise
lesson1-practice-task-viewport = (1.6) the viewport matrix: NDC x, y ∈ [−1, 1] onto [0, W] × [0, H] with y up; z kept
lesson1-practice-task-perspective = (1.3)–(1.5) the perspective projection of a vertical field of view in degrees, aspect W/H and the near and far distances (positive): near plane → NDC z = −1, far → +1, w = −z
lesson1-practice-start = viewport: x_s = (x + 1)·W/2 and y_s = (y + 1)·H/2, z unchanged — a scale by (W/2, H/2, 1) and a translation by (W/2, H/2, 0); glam's Mat4::from_cols_array_2d takes columns, so the translation is the last array. perspective: t = near·tan(fov/2) (fov in radians: to_radians()), r = t·aspect; build the squish persp→ortho (bottom row (0, 0, −1, 0), so w = −z) and the orthographic box [−r, r] × [−t, t] × [−far, −near] → [−1, 1]³, and return ortho · squish.
lesson1-practice-picture-caption = The lesson's model through your perspective and viewport matrices, shaded by its normal.
lesson1-practice-viewport_maps_ndc_corners_to_the_screen_corners-about = (1.6) on 640×480 and on 90×300, NDC (−1, −1) → (0, 0), (1, 1) → (W, H), (0, 0) → (W/2, H/2), z kept
lesson1-practice-perspective_maps_the_frustum_corners_onto_the_cube-about = (1.5) for fov 45°, aspect 4/3, near 0.1, far 50 and two other cameras (60°, 16/9, 0.5, 20; 90°, 3/4, 2, 7): the 8 frustum corners land on (±1, ±1, ±1), near at z = −1
lesson1-practice-clip_w_is_the_depth_in_front_of_the_camera-about = (1.4) w = −z_view, the depth along the view axis: (0.3, −0.2, −7) gets w = 7 and (−1, 2, −3.5) gets w = 3.5
lesson1-practice-nearer_points_get_smaller_depth-about = (1.5) NDC z grows with distance, so the depth test (smaller wins) keeps the nearer surface
lesson1-practice-upright_triangle_is_upright_in_the_image-about = (1.6) a triangle with its apex up, through your matrices, has its apex in a higher image row (smaller row number)
lesson1-practice-viewport-case-1 = the matrix is the reference's, yet the points land elsewhere: is it non-finite?
lesson1-practice-viewport-case-2 = viewport({ $w }, { $h }) applied to NDC { $v3 }
lesson1-practice-viewport-case-3 = { $v1 }; matrix rows { $v2 }
lesson1-practice-projection-hint-1 = the matrix is the reference's to 1e-4 of each entry, yet the check fails: is an entry non-finite?
lesson1-practice-corners-case-1 = { $v1 }; the worst of the 8 frustum corners is view-space { $v2 }
lesson1-practice-corners-case-2 = NDC { $v1 } ± 0.002
lesson1-practice-corners-case-3 = NDC { $v1 }; your matrix, rows: { $v2 }
lesson1-practice-nearer-points-get-smaller-depth-1 = { $v1 }: NDC z of the points at distances 0.5, 2, 5, 20 straight ahead
lesson1-practice-nearer-points-get-smaller-depth-2 = increasing from −1 (near) to +1 (far)
lesson1-practice-upright-triangle-is-upright-in-the-image-1 = both matrices are the reference's for this image, so the rows should be right: is a value non-finite?
lesson1-practice-upright-triangle-is-upright-in-the-image-2 = { $w }×{ $h } image, view-space apex (0, 0.6, −3) and base corner (−0.6, −0.6, −3) through your matrices
lesson1-practice-upright-triangle-is-upright-in-the-image-3 = the apex in a row above the base's (rows count down from the top), inside the image
lesson1-practice-upright-triangle-is-upright-in-the-image-4 = apex at screen { $v1 } → row { $apex_row }; base at { $v3 } → row { $base_row }
