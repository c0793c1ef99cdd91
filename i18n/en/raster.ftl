# tutor raster (src/raster_cmd.rs): its summary and the texts of its debug images.
raster-texture-unusable = { $scene }: its "texture" { $texture } cannot be used (the path is relative to the scene file)
raster-summary-scene = { $path }: { $w }×{ $h }, triangles { $triangles }
raster-summary-skipped = clipped { $clipped }, skipped { $skipped } (non-finite { $non_finite }, behind the near plane { $behind }, beyond the far plane { $beyond }, outside the view volume { $outside }, degenerate { $degenerate })
raster-summary-covered = covered { $covered } of { $pixels } pixels; { $fragments } fragments before the depth test (the sum of count.npy), { $shaded } shaded
raster-summary-texture = texture { $path } ({ $w }×{ $h })
raster-tri-title = Triangles: the id buffer, row 0 at the top
raster-tri-counts = { $triangles } triangles, { $covered } of { $pixels } pixels covered
raster-tri-colour = colour: the triangle that won the depth test (id.npy)
raster-tri-number = number: the triangle's index, at its centroid
raster-tri-too-many = too many triangles to number
raster-tri-yellow = yellow: edges on screen
raster-tri-cyan = cyan: the pieces of a triangle cut by clipping ({ $clipped } cut)
raster-tri-skipped = skipped, not drawn: { $list }
raster-skip-non-finite = non-finite
raster-skip-behind-near = behind the near plane
raster-skip-beyond-far = beyond the far plane
raster-skip-outside = outside the view volume
raster-skip-degenerate = zero area
raster-skip-culled = culled
raster-depth-title = Depth: window depth (z_ndc + 1)/2 of the winner
raster-depth-bar = depth
raster-depth-span = covered pixels span { $lo } … { $hi } (dark = near)
raster-depth-uncovered = uncovered pixels hold 1.0 (drawn as the background)
raster-depth-affine = (3.4) z_ndc is affine in screen space:
raster-depth-exact = the screen weights interpolate it exactly
raster-attr-title = Attributes: perspective-correct vs screen-space interpolation
raster-attr-bar = |difference|
raster-attr-persp = attr_persp: perspective-correct (3.2)
raster-attr-naive = attr_noperspective: screen-space (3.1)
raster-attr-diff = largest |persp − noperspective| over attr
raster-attr-rgb = rgb = attr[0..3], clamped to 0..1 for display (the .npy files keep the raw values)
raster-attr-largest = largest difference { $max } (red ring) at column { $col }, row { $row }, i.e. array [{ $row }, { $col }]; it is 0 where all w are equal
raster-tex-title = Texture: nearest vs bilinear
raster-tex-nearest = tex_nearest (5.1)
raster-tex-linear = tex_linear: bilinear (5.3)
raster-tex-sampled = texture { $w }×{ $h } sampled at the perspective-correct (u, v) = (attr[0], attr[1])
raster-tex-uv = u left to right, v bottom to top; out-of-range uv is clamped to the edge
