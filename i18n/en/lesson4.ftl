lesson4-title = The Blinn-Phong terms
lesson4-in-one-line = Blinn-Phong splits the light leaving a surface point into three terms.
lesson4-formula-4_1-meaning = Ambient: a constant stand-in for light bounced around the scene; it depends on neither the light's position nor the normal.
lesson4-formula-4_2-meaning = Diffuse (Lambert): the light reaching p, I/r² with r the distance to the light, times the cosine between the normal and the direction to the light, clamped at 0 for a light behind the surface.
lesson4-formula-4_3-meaning = Specular: the same falloff times the cosine between n and the half vector, raised to p; it is largest (ks·I/r²) where n = h, and a larger p makes the highlight smaller.
lesson4-formula-4_4-meaning = The half vector, halfway between the unit directions to the light and to the eye: n = h exactly when the surface would mirror the light into the eye.
lesson4-formula-4_5-meaning = Flat shading evaluates the light L = La + Ld + Ls once per triangle, with the normal of its plane: every facet shows one colour.
lesson4-formula-4_6-meaning = Gouraud shading evaluates L at the vertices, with the vertex normals, and interpolates the colours: the colour inside a triangle never exceeds its brightest vertex, so a highlight smaller than the triangles is lost.
lesson4-formula-4_7-meaning = Phong shading (not the Phong reflection model) interpolates the normal, re-normalizes it and evaluates L at every pixel: what the course's fragment shader and the rest of this lesson do.
lesson4-summary = Blinn-Phong splits the light leaving a surface point into three terms: an ambient constant that stands in for light bounced around the scene (4.1), a diffuse term that depends only on the angle between the normal and the light and falls off with the squared distance to it (4.2), and a specular highlight, largest where the normal lines up with the half vector between the light and the eye (4.3, 4.4). The rasterizer hands the fragment shader each pixel's interpolated view-space position p and its interpolated normal, re-normalized (perspective-correct here; the course interpolates naively), and src/shading.rs evaluates the terms there, for each light, and adds them. The scene is the course's: eye (0, 0, 10), lights at (20, 20, 20) and (−20, 20, 0) of intensity 500, ka = 0.005, kd = (148, 121, 92)/255, ks = 0.7937, p = 150, ambient intensity 10. Two quirks of the course's framework are kept so the numbers match the assignment: the lights and the eye are given as view-space numbers and used against the view-space p without being transformed (so the 'eye' at (0, 0, 10) is not the camera, which sits at the view-space origin; v is a few degrees off the true direction to the camera), and the ambient is added once per light, twice in all.
lesson4-step-1 = Rasterize the model; for every pixel take p, the interpolated view-space position, and n = normalize(interpolated normal) (interpolated unit normals are shorter than 1 between vertices).
lesson4-step-2 = For each light: l = (light − p)/|light − p|, r² = |light − p|², v = (eye − p)/|eye − p| (4.4).
lesson4-step-3 = (4.1) La = ka·Ia: no vectors at all.
lesson4-step-4 = (4.2) Ld = kd·(I/r²)·max(0, n·l): zero where the light is behind the surface.
lesson4-step-5 = (4.4) h = normalize(l + v), then (4.3) Ls = ks·(I/r²)·max(0, n·h)^p.
lesson4-step-6 = Add La + Ld + Ls over the lights (the course adds La inside the loop, once per light), scale by 255 and clamp.
lesson4-step-7 = Where to evaluate it: once per triangle (flat, (4.5)), once per vertex with the colours interpolated (Gouraud, (4.6)), or once per pixel with the normal interpolated (Phong shading, (4.7)) — the last is what the course's fragment shader does.
lesson4-step-8 = Note: (4.3) has no n·l > 0 factor. With the eye in front and a light just behind the horizon, h can still face out: for l = (0.6, 0, −0.8) and v = (0, 0, 1), n·h = 0.32, a factor 10⁻⁵ for p = 10 and 10⁻⁷⁵ for p = 150. Many renderers multiply Ls by (n·l > 0); the course does not.
lesson4-look-1 = Terms: the ambient is flat (0.1 = 2·ka·Ia everywhere); the diffuse is brightest where n faces a light and 0 past the terminator; the specular is two small spots, one per light; the sum is what the frame shows.
lesson4-look-2 = Probe: h lies halfway between l and v; n·h close to 1 is why the probe is bright in the specular. v looks short on the camera view because it points almost at the camera: the side view shows its length.
lesson4-look-3 = Exponents: the peak stays ks·I/r² for every p; only the size of the highlight changes, with θ½ = acos(0.5^(1/p)) (21° for p = 10, 5.5° for p = 150).
lesson4-look-4 = Falloff: on the plane the measured falloff lies on I/r², a quarter at twice the distance, not on I/r.
lesson4-look-5 = Frequencies: flat shading shows the facets; Gouraud is smooth but its highlight is only as bright as the brightest vertex, so on the coarse sphere it is dim or gone; Phong shading finds the full peak ks·I/r² between the vertices.
lesson4-look-6 = Mistakes: no max(0, ·) darkens below the ambient; I/r and an unnormalized h wash out to white; Phong's reflect vector with the same p makes a smaller highlight.
lesson4-mod-run-1 = --size { $v1 }x{ $v2 } is too large for lesson4, which draws about twenty panels of that size; use at most { $max_pixels } pixels per panel, e.g. --size 2048x2048
lesson4-mod-run-2 = the falloff figure needs assets/plane.obj
lesson4-mod-run-3 = { $model } covers no pixel of the { $v2 }x{ $v3 } image; try a larger --size or another --model
lesson4-mod-run-4 = { $model } ({ $triangles } triangles{ $v3 })
lesson4-mod-run-5 = model matrix
lesson4-mod-run-6 = fitted into the unit sphere, then rotate_y(140°)·scale(2.5)
lesson4-mod-run-7 = rotate_y(140°)·scale(2.5), as the course
lesson4-mod-run-8 = image (per panel)
lesson4-mod-run-9 = fragments shaded
lesson4-mod-run-10 = triangles skipped
lesson4-mod-run-11 = fragments with a zero or non-finite normal (unshaded)
lesson4-mod-run-12 = La (both lights)
lesson4-mod-run-13 = Ld (both lights)
lesson4-mod-run-14 = Ls (both lights)
lesson4-mod-run-15 = { $name }: red min … max
lesson4-mod-run-16 = probe pixel (x, y from the bottom)
lesson4-mod-run-17 = probe p (view space)
lesson4-mod-run-18 = probe n
lesson4-mod-run-19 = probe l (light 1)
lesson4-mod-run-20 = probe v
lesson4-mod-run-21 = probe h
lesson4-mod-run-22 = probe r² (light 1)
lesson4-mod-run-23 = probe La, Ld, Ls of light 1 (RGB)
lesson4-mod-run-24 = probe shaded, both lights (RGB)
lesson4-mod-run-25 = At the probe, term by term
lesson4-mod-worked-probe-1 = p = { $v1 }   n = { $v2 }   eye = { $v3 }
lesson4-mod-worked-probe-light = light { $k } at { $position }, I = { $intensity }
lesson4-mod-worked-probe-light-sum = light { $k }: La + Ld + Ls = { $la } + { $ld } + { $ls } = { $sum }
lesson4-mod-worked-probe-total = sum over both lights (ambient twice) = { $total }
lesson4-mod-worked-probe-bytes = in 8-bit steps { $total }·255 = { $bytes }
lesson4-mod-run-4-computed = , normals computed
lesson4-label-model = model
lesson4-label-interpolation = interpolation
lesson4-label-perspective-correct = perspective-correct
lesson4-label-sum = sum
lesson4-figures-text-1 = > 3.4·10³⁸ (f32 overflow)
lesson4-figures-text-2 = < −3.4·10³⁸ (f32 overflow)
lesson4-figures-terms-figure-1 = { $tag } { $name } { $k_text }: red { $v4 }
lesson4-figures-terms-figure-2 = The three terms of (4.1)–(4.3), each summed over the course's two lights, and their sum, which is the frame the shader writes. Each term panel is multiplied by the factor k written after its name, k = 1/peak with peak the term's largest value in any channel, so that the peak shows as full brightness (the ambient, a constant, becomes flat white); the sum is shown as written, ×1, clamped at 1 ({ $clamped } pixels clip). The numbers after “red” are the red channel's min and max over the model (for these colours red is also the largest channel, so its max is the peak). The ambient is 2·ka·Ia = 2·0.005·10 = 0.1 everywhere: the course adds it once per light. The diffuse is 0 where both lights are behind the surface; the specular is two small spots, one per light.
lesson4-figures-terms-figure-3 = La, red min … max
lesson4-figures-terms-figure-4 = Ld, red min … max
lesson4-figures-terms-figure-5 = Ls, red min … max
lesson4-figures-terms-figure-6 = sum, red min … max
lesson4-figures-terms-figure-7 = pixels clamped at 1
lesson4-figures-terms-figure-8 = pixels drawn
lesson4-figures-terms-figure-9 = Ambient, diffuse and specular, and their sum
lesson4-figures-probe-lines-1 = probe pixel ({ $x }, { $y }); light 1 at (20, 20, 20), I = { $intensity }
lesson4-figures-probe-lines-2 = p = { $v1 } (view space)
lesson4-figures-probe-lines-3 = r² = { $r2 },  I/r² = { $intensity }/{ $r2 } = { $falloff }
lesson4-figures-probe-lines-4 = n·l = { $n_dot_l },  n·h = { $n_dot_h }
lesson4-figures-probe-lines-5 = (n·h)^p = { $n_dot_h }^{ $p } = { $power }
lesson4-figures-probe-lines-6 = (4.1) La = ka·Ia = { $ka }·{ $ia } = { $la }
lesson4-figures-probe-lines-7 = (4.2) Ld = kd·(I/r²)·max(0, n·l) = { $kd }·{ $falloff }·{ $v3 } = { $ld }
lesson4-figures-probe-lines-8 = (4.3) Ls = ks·(I/r²)·max(0, n·h)^p = { $ks }·{ $falloff }·{ $power } = { $ls }
lesson4-figures-probe-lines-9 = light 1: La + Ld + Ls = { $la } + { $ld } + { $ls } = { $sum1 }
lesson4-figures-probe-lines-10 = both lights: light 1 + light 2 = { $sum1 } + { $sum2 } = { $total }
lesson4-figures-probe-lines-11 = (values: red channel, each from the digits above it)
lesson4-figures-probe-figure-1 = l   n·l = { $n_dot_l }
lesson4-figures-probe-figure-2 = h   n·h = { $n_dot_h }
lesson4-figures-probe-figure-3 = the camera's view, shaded (the sum)
lesson4-figures-probe-figure-4 = dashed: the region zoomed on the right
lesson4-figures-probe-figure-5 = probe ({ $x }, { $y })
lesson4-figures-probe-figure-6 = side view from −x, orthographic (model dimmed):
lesson4-figures-probe-figure-7 = z_view → right, toward the eye; y_view ↑
lesson4-figures-probe-figure-8 = the probe on the model
lesson4-figures-probe-figure-9 = n, l, v, h projected like the model, ×{ $zoom }
lesson4-figures-probe-figure-10 = the same arrows from the side
lesson4-figures-probe-figure-11 = the numbers at the probe
lesson4-figures-probe-figure-12 = on the flank of light 1's highlight
lesson4-figures-probe-figure-13 = light 1's brightest specular pixel (this model shows no clear highlight at this p)
lesson4-figures-probe-figure-14 = which is why this pixel is bright in the specular term
lesson4-figures-probe-figure-15 = so the specular term is negligible here
lesson4-figures-probe-figure-16 = At the probe pixel ({ $x }, { $y }), { $where_ }: the normal n, the direction to light 1 l, the direction to the eye v and the half vector h, each { $length } view units long, drawn from the probe's interpolated view-space position p. Top right: projected to the screen like the model (zoomed ×{ $zoom }). There v is almost a dot and n and h are short because they point nearly at the camera, and h falls along l, since adding v, which points at the camera, changes mostly the depth. The course's eye point (0, 0, 10) is used in view space, so v is { $angle_to_camera }° off the true direction to the camera at the view origin. Bottom left: a side view seen from −x with an orthographic projection, which keeps the y and z parts of each arrow at true length (the x parts are not shown). h lies halfway between l and v; n·h = { $nh_shown }, about { $v8 }° between n and h, gives (n·h)^{ $p } = { $nh_shown }^{ $p } = { $factor }, { $bright }.
lesson4-figures-probe-figure-17 = n, l, v and h at the probe, and each term's value
lesson4-figures-probe-figure-18 = probe pixel (x, y from the bottom)
lesson4-figures-probe-figure-19 = La, Ld, Ls of light 1 (red)
lesson4-figures-probe-figure-20 = angle between v and the true direction to the camera
lesson4-figures-exponents-figure-1 = p = { $p }: the sum, ×1
lesson4-figures-exponents-figure-2 = ×{ $k }, the row's scale
lesson4-figures-exponents-figure-3 = p = { $p }: Ls max { $v2 }, { $shown_as }
lesson4-figures-exponents-figure-4 = p = { $p }: θ½ = acos(0.5^(1/p)); light 1's highlight (n·h)^p ≥ ½
lesson4-figures-exponents-figure-5 = { $v1 }°; { $area } px
lesson4-figures-exponents-figure-6 = highlight area p=10 / p=150: measured, and (θ½ ratio)²
lesson4-figures-exponents-figure-7 = { $measured }, { $predicted }
lesson4-figures-exponents-figure-8 = The exponent p of (4.3) sets the highlight's size, not its peak: at n = h, (n·h)^p = 1 for every p, so the peak is ks·I/r² in all three (bottom row, one shared scale { $v1 }, 1 over the largest max). p = 10's max is a little higher because its broad lobes overlap: at its brightest pixel light 1 gives { $v2 } and light 2 adds { $v3 }. (n·h)^p falls to one half at θ½ = acos(0.5^(1/p)) between n and h: { $v4 }° for p = 10, { $v5 }° for p = 50, { $v6 }° for p = 150 (the course's value). Light 1's highlight covers { $v7 } / { $v8 } / { $v9 } pixels where (n·h)^p ≥ ½; the area ratio { $measured } between p = 10 and p = 150 is close to (θ½ ratio)² = { $predicted }, as a small spot's area grows with its angular radius squared.
lesson4-figures-exponents-figure-9 = The specular exponent p = 10, 50, 150
lesson4-frequencies-coarse-sphere-1 = a coarse UV sphere ({ $segments } segments × { $rings } rings, built in lesson 4)
lesson4-frequencies-frequencies-figure-1 = cyan ring: where Phong's highlight peaks
lesson4-frequencies-frequencies-figure-2 = { $tag } { $v2 }: the sum, ×1
lesson4-frequencies-frequencies-figure-3 = yellow dots: the vertices, where
lesson4-frequencies-frequencies-figure-4 = Gouraud evaluates (4.3)
lesson4-frequencies-frequencies-figure-5 = one scale for this row: { $v1 }, Phong's peak
lesson4-frequencies-frequencies-figure-6 = { $v1 }: Ls peak { $peak }, shown ×{ $k }
lesson4-frequencies-frequencies-figure-7 = { $v1 } triangles
lesson4-frequencies-frequencies-figure-8 = peak Ls (red, both lights): flat, Gouraud, Phong
lesson4-frequencies-frequencies-figure-9 = largest Ls at a front-facing vertex
lesson4-frequencies-frequencies-figure-10 = from Phong's peak to the nearest vertex
lesson4-frequencies-frequencies-figure-11 = { $nearest } px
lesson4-frequencies-frequencies-figure-12 = The same Blinn-Phong (4.1)–(4.4) evaluated at three frequencies on a sphere of only { $v1 } triangles ({ $v2 } segments × { $v3 } rings, 22.5° apart), in the course's scene. Flat (4.5): once per triangle, at its centroid with its face normal: every facet one colour. Gouraud (4.6): once per vertex, and the rasterizer interpolates the colours: smooth, but a highlight can only be as bright as the brightest vertex. Phong (4.7): the normal is interpolated and re-normalized and the terms evaluated at every pixel, as in the rest of this lesson. Bottom row: the specular term alone, all three multiplied by one scale { $v4 }, so that Phong's peak is full white and the others' peaks show how much of it they keep. With p = 150 the highlight is about 11° wide (twice θ½) while the vertices are 22.5° apart; the nearest vertex is { $nearest } px from Phong's peak, so Gouraud's highlight peaks at { $v6 } (the largest Ls at any front vertex, { $v7 }) instead of { $v8 }: it is lost between the vertices. Flat shading's peak, { $v9 }, is that of the best-facing facet's centroid.
lesson4-frequencies-frequencies-figure-13 = Shading frequencies: flat, Gouraud, Phong
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-1 = Phong shading: the largest Ls on the coarse sphere, against ks·I/r² of the nearer light at that pixel's p (within 5%: the nearest pixel centre is a degree or two from n = h)
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-2 = per-pixel shading must reach the highlight's peak ks·I/r² where n = h: interpolate the normal, re-normalize it and evaluate (4.3) at every pixel (4.7)
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-3 = Gouraud shading: the largest Ls against the largest Ls at a front-facing vertex
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-4 = at most that vertex's { $best_vertex }, and at least 90% of it
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-5 = interpolated colours cannot exceed their vertices (4.6): evaluate at the vertices, interpolate the colour, evaluate nothing per pixel
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-6 = Gouraud's peak against Phong's on 22.5°-spaced vertices, with a p = 150 highlight 11° wide
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-7 = below a quarter of Phong's { $phong_peak }
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-8 = no vertex lies in the highlight, so Gouraud must miss it (4.6)
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-9 = flat shading: distinct Ls values over the image, against the number of triangles
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-10 = at most { $v1 } (one per triangle), peak at most Phong's
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-11 = { $facet_values } values, peak { $flat_peak }
lesson4-frequencies-gouraud-loses-the-highlight-between-the-vertices-12 = flat shading evaluates once per triangle, at its centroid with its face normal (4.5)
lesson4-plots-lobe-figure-1 = θ: angle between n and h, degrees
lesson4-plots-lobe-figure-2 = max(0, n·h)^p
lesson4-plots-lobe-figure-3 = p = { $p }: θ½ = { $t_half }°
lesson4-plots-lobe-figure-4 = θ½ for p = { $p }
lesson4-plots-lobe-figure-5 = The specular lobe max(0, n·h)^p against the angle between n and h
lesson4-plots-lobe-figure-6 = The factor (4.3) puts on the light, as a function of θ, the angle between the normal and the half vector (n·h = cos θ for unit vectors). Every curve is 1 at θ = 0 (n = h); a larger p makes the lobe narrower, so the highlight smaller. The dots mark θ½ = acos(0.5^(1/p)), where the factor is one half (dashed line). p = 1 is shown for comparison: it is as broad as the diffuse cosine.
lesson4-plots-falloff-figure-1 = light, 1 above the plane (r = 1 at its foot)
lesson4-plots-falloff-figure-2 = Ld = kd·(I/r²)·max(0, n·l), kd = 1, I = 1, ×1
lesson4-plots-falloff-figure-3 = dashed orange: the sampled row
lesson4-plots-falloff-figure-4 = r: distance from the light
lesson4-plots-falloff-figure-5 = light reaching p
lesson4-plots-falloff-figure-6 = I/r² (4.2): the falloff
lesson4-plots-falloff-figure-7 = I/r: the mistake
lesson4-plots-falloff-figure-8 = white dots: Ld/(kd·n·l), from the render
lesson4-plots-falloff-figure-9 = pink dots: Ld itself; dashed: I·(1/r)/r² = 1/r³
lesson4-plots-falloff-figure-10 = a plane under a light 1 unit above it
lesson4-plots-falloff-figure-11 = along the dashed row, against r
lesson4-plots-falloff-figure-12 = pixels sampled on the row
lesson4-plots-falloff-figure-13 = largest |falloff·r² − I| on the row
lesson4-plots-falloff-figure-14 = sample nearest r = 2: r, falloff, Ld
lesson4-plots-falloff-figure-15 = { $r }, { $f }, { $ld }
lesson4-plots-falloff-figure-16 = The 1/r² falloff on a lit plane
lesson4-plots-falloff-figure-17 = A plane 6 units wide (assets/plane.obj scaled by 3) under a light of intensity I = 1 placed 1 unit above its centre, in world space and moved into view space with the geometry (unlike the course's lights). Left: the diffuse term (4.2) with kd = 1, shown ×1. Right: for every pixel on the dashed row, the light the render let reach p, Ld/(kd·n·l) (white dots), against the distance r to the light: the dots lie on I/r² (largest deviation { $worst }), a quarter at r = 2, not on I/r (grey dashed, the mistake). Ld itself (pink) falls faster, as 1/r³, because on a plane n·l = 1/r too.
lesson4-mistake-NoClamp-hint = missing max(0, ·): a light behind the surface gives negative light (4.2, 4.3)
lesson4-mistake-OverR-hint = divided by r instead of r²: the falloff is I/r² with r² = |light − p|² (4.2, 4.3)
lesson4-mistake-NoFalloff-hint = no falloff: the light reaching p is I/r², not I (4.2, 4.3)
lesson4-mistake-UnnormalizedHalf-hint = h = l + v not normalized: |l + v| is up to 2, so n·h can exceed 1 (4.4)
lesson4-mistake-PhongReflect-hint = used the reflect vector (Phong, (r·v)^p) instead of the half vector (Blinn-Phong, (n·h)^p) (4.3, 4.4)
lesson4-mistake-HalfIsLight-hint = h built from l alone: h = normalize(l + v) needs the view direction too (4.4)
lesson4-mistake-ViewFlipped-hint = v points from the eye to the point: v = normalize(eye − p), toward the eye (4.4)
lesson4-mistake-AmbientFromLight-hint = ambient scaled by n·l: La = ka·Ia does not depend on the light (4.1)
lesson4-mistake-UnnormalizedLight-hint = l is not normalized: l = (light − p)/r is a unit vector; used as it is, n·l carries a factor r and tilts h toward the light (4.2, 4.4)
lesson4-mistake-UnnormalizedView-hint = v is not normalized: v = (eye − p)/|eye − p| is a unit vector; used as it is, h leans toward the eye (4.4)
lesson4-mistake-LightFlipped-hint = l points from the light to the point: l = normalize(light − p), from p toward the light (4.2)
lesson4-mistake-FromOrigin-hint = l, r and v were measured from the origin: they start at the shading point, l = normalize(light − p), r = |light − p|, v = normalize(eye − p) (4.2, 4.4)
lesson4-mistake-NoExponent-hint = the exponent p is missing: Ls = ks·(I/r²)·max(0, n·h)^p — the power makes the highlight small (4.3)
lesson4-mistake-CourseExponent-hint = the exponent is fixed to 150, the course's value: raise max(0, n·h) to the exponent passed in (4.3)
lesson4-mistake-NoClamp-label = no max(0, ·)
lesson4-mistake-OverR-label = I/r instead of I/r²
lesson4-mistake-NoFalloff-label = no falloff
lesson4-mistake-UnnormalizedHalf-label = h = l + v, not normalized
lesson4-mistake-PhongReflect-label = Phong: (r·v)^p
lesson4-mistake-HalfIsLight-label = h = l
lesson4-mistake-ViewFlipped-label = v = p − eye
lesson4-mistake-AmbientFromLight-label = ambient × n·l
lesson4-mistake-UnnormalizedLight-label = l = light − p, not normalized
lesson4-mistake-UnnormalizedView-label = v = eye − p, not normalized
lesson4-mistake-LightFlipped-label = l = p − light
lesson4-mistake-FromOrigin-label = l, r, v from the origin
lesson4-mistake-NoExponent-label = no exponent
lesson4-mistake-CourseExponent-label = exponent 150
lesson4-term-Ambient-name = ambient La
lesson4-term-Diffuse-name = diffuse Ld
lesson4-term-Specular-name = specular Ls
lesson4-mistakes-diagnose-1 = your { $v1 } equals that of this mistake: { $v2 }
lesson4-mistakes-mistakes-figure-1 = correct: (4.1)–(4.4) as written
lesson4-mistakes-mistakes-figure-2 = { $v1 } … { $v2 } (in f64)
lesson4-mistakes-mistakes-figure-3 = { $label }: red { $range }
lesson4-mistakes-mistakes-figure-4 = { $label }: red min … max; pixels changed
lesson4-mistakes-mistakes-figure-5 = { $range }; { $n }
lesson4-mistakes-mistakes-figure-6 = n not re-normalized
lesson4-mistakes-mistakes-figure-7 = shortest interpolated normal
lesson4-mistakes-mistakes-figure-8 = h = l + v: largest (n·h)^p, in f64
lesson4-mistakes-mistakes-figure-9 = h = l + v: pixels where (n·h)^p passes f32's largest value 3.4·10³⁸
lesson4-mistakes-mistakes-figure-10 = What the common mistakes look like
lesson4-mistakes-mistakes-figure-11 = The frame as (4.1)–(4.4) make it (top left), then with one mistake each, all shown ×1 and clamped, with the red channel's min … max before clamping. Without max(0, ·) a light behind the surface subtracts light: the side facing away from one light goes darker than the ambient, and values go negative. Dividing by r instead of r² makes the light r times too strong (r ≈ 29 and 39 here), so nearly all is white. An unnormalized h = l + v has a length near 2, so (n·h)^150 explodes into a white disc: (n·h)^150 reaches { $v1 }, past f32's largest value 3.4·10³⁸, on { $overflowed } pixels, where a float render holds +∞ (the panel's maximum, { $v3 }, is the sum computed in f64). Phong's reflect vector with the same p gives a smaller highlight: the angle between r and v is about twice the angle between n and h. Shading with the interpolated normal without re-normalizing it (shortest { $shortest }) dims the highlight between vertices ({ $n } pixels change). The checkpoints' hints name these mistakes when your numbers reproduce one.
lesson4-checks-terms_match_hand_computed_values_at_probe_points-about = La, Ld, Ls at three points equal the arithmetic written out by hand
lesson4-checks-light_behind_the_surface_gives_no_diffuse_or_specular-about = n·l < 0 gives Ld = 0, and n·h < 0 gives Ls = 0: no negative light, no NaN
lesson4-checks-specular_peaks_where_n_equals_h-about = turning n through the plane of l and v, Ls peaks at n = h with the value ks·I/r²
lesson4-checks-intensity_falls_off_as_one_over_r_squared-about = doubling the distance to the light quarters Ld and Ls
lesson4-checks-ambient_is_independent_of_the_light_direction-about = La = ka·Ia for lights all around the point, near and far, in front and behind
lesson4-checks-half_vector_is_unit_and_halfway_between_l_and_v-about = |h| = 1 and h makes equal angles with l and v, in their plane
lesson4-checks-the_course_adds_the_ambient_once_per_light-about = with the lights behind the surface, the sum over n lights is n·ka·Ia
lesson4-checks-gouraud_loses_the_highlight_between_the_vertices-about = on a 22.5°-spaced sphere Phong shading peaks at ks·I/r², Gouraud only at its brightest vertex, flat once per facet
lesson4-checks-rendered_sphere_matches_the_formulas_on_the_true_sphere-about = the shaded sphere mesh agrees with Blinn-Phong on the exact sphere under each pixel centre
lesson4-checks-compare-1 = recompute { $v1 } by hand for { $name }: the values are written out in checks.rs
lesson4-checks-compare-2 = { $name }: { $v2 } ({ $channel })
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-1 = light (3,0,−4), eye (0,0,−10): n·l = −0.8, n·h < 0
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-2 = light (0,4,−3), eye (−6,0,−8)
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-3 = light just below the horizon, eye behind
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-4 = light straight behind, eye straight in front: l = −v, h undefined
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-5 = Ld = kd·(I/r²)·max(0, n·l): clamp n·l at 0 (4.2)
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-6 = Ls = ks·(I/r²)·max(0, n·h)^p: clamp n·h at 0 before the power; for l = −v, h = normalize(0) is NaN and max(0, NaN) must still give 0 (4.3)
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-7 = { $what }: Ld (R)
lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-8 = { $what }: Ls (R)
lesson4-checks-specular-peaks-where-n-equals-h-1 = the peak sits at n = l: h was built from l alone; h = normalize(l + v) (4.4)
lesson4-checks-specular-peaks-where-n-equals-h-2 = the peak is not halfway between l (60°) and v (−20°): is v = normalize(eye − p), pointing to the eye? (4.4)
lesson4-checks-specular-peaks-where-n-equals-h-3 = the peak is near but not at h: check that h = normalize(l + v) (4.4)
lesson4-checks-specular-peaks-where-n-equals-h-4 = the peak is ks·I/r = 0.8·25/5: divided by r instead of r² (4.3)
lesson4-checks-specular-peaks-where-n-equals-h-5 = the peak is ks·I = 0.8·25: no falloff, the light reaching p is I/r² (4.3)
lesson4-checks-specular-peaks-where-n-equals-h-6 = the peak exceeds ks·I/r²: h = l + v not normalized, so n·h > 1 (4.4)
lesson4-checks-specular-peaks-where-n-equals-h-7 = at n = h, (n·h)^p = 1, so the peak must be ks·I/r² = 0.8·25/25 = 0.8: check the falloff I/r² (4.3)
lesson4-checks-specular-peaks-where-n-equals-h-8 = angle of n (degrees from +z) where Ls is largest; l at 60°, v at −20°
lesson4-checks-specular-peaks-where-n-equals-h-9 = Ls at its peak, ks = 0.8, I/r² = 1
lesson4-checks-intensity-falls-off-as-one-over-r-squared-1 = the ratio is ½: divided by r instead of r² (4.2, 4.3)
lesson4-checks-intensity-falls-off-as-one-over-r-squared-2 = the ratio is 1: no falloff, the light reaching p is I/r² (4.2, 4.3)
lesson4-checks-intensity-falls-off-as-one-over-r-squared-3 = the ratio is { $ratio }: the falloff must be I/r² with r² = |light − p|² (4.2, 4.3)
lesson4-checks-intensity-falls-off-as-one-over-r-squared-4 = Ld(r = { $v1 }) / Ld(r = { $d }), light along n
lesson4-checks-intensity-falls-off-as-one-over-r-squared-5 = Ls(r = { $v1 }) / Ls(r = { $d }), light along n
lesson4-checks-intensity-falls-off-as-one-over-r-squared-6 = Ld (R) at r = 8 with I = 16, kd = 0.25
lesson4-checks-ambient-is-independent-of-the-light-direction-1 = light at { $position }, n = { $n }, eye = { $eye }
lesson4-checks-ambient-is-independent-of-the-light-direction-2 = La is 0 here: the ambient is ka·Ia whatever the light does (4.1)
lesson4-checks-ambient-is-independent-of-the-light-direction-3 = La changed with the light: it is ka·Ia, with no n·l and no I/r² (4.1)
lesson4-checks-ambient-is-independent-of-the-light-direction-4 = largest |La − ka·Ia| over 104 lights × 2 eyes × 2 normals (at { $v1 })
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-1 = p = { $p }, light { $light }, eye { $eye }
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-2 = |h| = |l + v|: h = l + v not normalized (4.4)
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-3 = h = (l + v)/2 is not a unit vector unless l = v: divide by |l + v| (4.4)
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-4 = h must be a unit vector: h = (l + v)/|l + v| (4.4)
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-5 = |h| at { $what }
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-6 = angle(h, l) − angle(h, v) in degrees at { $what }
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-7 = h must bisect l and v: are l and v both unit and both pointing away from p? (4.4)
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-8 = h·(l × v), out of the plane of l and v, at { $what }
lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-9 = h must lie in the plane of l and v: h = normalize(l + v) (4.4)
lesson4-checks-the-course-adds-the-ambient-once-per-light-1 = the ambient was added once in all; the course's framework adds it inside the loop over lights, once per light
lesson4-checks-the-course-adds-the-ambient-once-per-light-2 = the sum is below the ambient: a light behind the surface subtracts light; missing max(0, ·) in (4.2)
lesson4-checks-the-course-adds-the-ambient-once-per-light-3 = a light behind the surface adds light: missing max(0, ·) in (4.2)/(4.3), or Phong's reflect vector in (4.3)
lesson4-checks-the-course-adds-the-ambient-once-per-light-4 = with every light behind the surface the sum is the ambient alone, ka·Ia once per light
lesson4-checks-the-course-adds-the-ambient-once-per-light-5 = { $count } light(s) behind the surface: sum (R)
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-1 = the sphere asset
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-2 = run from the repository, or set TUTOR_ASSETS
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-3 = pixels compared
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-4 = more than 1000
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-5 = the sphere did not render where expected: check the scene's matrices
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-6 = largest distance between the interpolated p and the exact sphere point
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-7 = the shading point must be the interpolated view-space position (varyings.p_view), not a vertex or a world-space point
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-8 = largest |shaded − exact| over the pixels (worst at { $worst_at })
lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-9 = if the other checkpoints pass: shade at the interpolated view-space p with n = normalize(interpolated normal); an unnormalized normal dims the highlight by up to 0.19
lesson4-practice-point-a = point A (light (0, 0, 5), I = 25, eye (0, 0, 10), n = +z, p = 0, exponent 10)
lesson4-practice-point-b = point B (light (3, 0, 4), I = 50, eye (0, 0, 10), n = +z, p = 0, exponent 10)
lesson4-practice-point-c = point C (p = (1, 1, 1), n = (0, 0.6, 0.8), light (1, 5, 4), I = 100, eye (1, 1, 3), exponent 4)
lesson4-practice-point-behind = p = 0, n = +z, light (1, 0, −3) below the surface, I = 10, eye (−1, 0.5, 1), exponent 2
lesson4-practice-point-above = p = 0, n = +z, light I = 16 straight above
lesson4-practice-task-ambient = (4.1) La = ka·Ia
lesson4-practice-task-diffuse = (4.2) Ld = kd·(I/r²)·max(0, n·l), l the unit vector from p to the light, r its distance
lesson4-practice-task-specular = (4.3), (4.4) Ls = ks·(I/r²)·max(0, n·h)^p, h = normalize(l + v), v the unit vector from p to the eye
lesson4-practice-start = ambient is one product (Vec3 * Vec3 is component-wise). For diffuse and specular: to_light = light.position − p, r² = to_light.length_squared(), l = to_light / r (unit), the light arriving is light.intensity / r². diffuse: kd · arriving · n.dot(l).max(0.0). specular: v = (eye − p).normalize(), h = (l + v).normalize(), ks · arriving · n.dot(h).max(0.0).powf(exponent).
lesson4-practice-picture-caption = The lesson's model in the course's scene (two lights, eye at z = 10), lit with your ambient + diffuse + specular.
lesson4-practice-ambient_is_ka_times_ia-about = (4.1) ka = (0.1, 0.2, 0.3), Ia = (2, 4, 0.5) give La = (0.2, 0.8, 0.15)
lesson4-practice-diffuse_matches_hand_computed_values-about = (4.2) at three worked points: kd·1, kd·1.6 and kd·3.84 with kd = (0.25, 0.5, 1)
lesson4-practice-specular_matches_hand_computed_values-about = (4.3) at the same points: 0.5, 0.59049 and 1.874048
lesson4-practice-light_behind_gives_no_diffuse_or_specular-about = (4.2), (4.3) a light below the surface gives exactly zero diffuse and specular
lesson4-practice-light_falls_off_as_one_over_r_squared-about = (4.2) moving the light from distance 2 to 4 straight above divides the diffuse term by 4
lesson4-practice-hint-1 = your { $v1 } equals that of { $v2 } mistakes, which give the same { $v3 } here (your { $v4 } does not tell them apart): { $v5 }
lesson4-practice-expected-text-1 = at this point l = normalize(light − p) = { $v1 }, r² = |light − p|² = { $r2 }, n·l = { $v3 }: kd·(I/r²)·max(0, n·l) = { $v4 } (4.2)
lesson4-practice-expected-text-2 = at this point l = { $v1 }, v = normalize(eye − p) = { $v2 }, h = normalize(l + v) = { $v3 }, n·h = { $v4 }, r² = { $r2 }: ks·(I/r²)·max(0, n·h)^p = { $v6 } (4.3), (4.4)
lesson4-practice-compare-1 = diffuse(kd = { $v1 }, …) at { $v2 }
lesson4-practice-compare-2 = specular(ks = 0.5, …) at { $v1 }
lesson4-practice-ambient-is-ka-times-ia-1 = Ia is missing: La = ka·Ia (4.1)
lesson4-practice-ambient-is-ka-times-ia-2 = ka is missing: La = ka·Ia (4.1)
lesson4-practice-ambient-is-ka-times-ia-3 = added instead of multiplied: La = ka·Ia, component by component (4.1)
lesson4-practice-ambient-is-ka-times-ia-4 = the course's Ia = (10, 10, 10) is written in: use the ambient intensity passed in, La = ka·Ia (4.1)
lesson4-practice-ambient-is-ka-times-ia-5 = La = ka·Ia, the product of two colours, component by component (4.1): here { $v1 }
lesson4-practice-ambient-is-ka-times-ia-6 = ambient(ka = { $v1 }, Ia = { $v2 })
lesson4-practice-light-behind-gives-no-diffuse-or-specular-1 = diffuse and specular at { $v1 }
lesson4-practice-light-behind-gives-no-diffuse-or-specular-2 = diffuse (0, 0, 0) and specular (0, 0, 0)
lesson4-practice-light-behind-gives-no-diffuse-or-specular-3 = diffuse { $v1 }, specular { $v2 }
lesson4-practice-light-falls-off-as-one-over-r-squared-1 = diffuse with kd = (0.25, 0.5, 1), n = +z at p = 0, light I = 16 straight above at distance 2, then 4
lesson4-practice-light-falls-off-as-one-over-r-squared-2 = (1, 2, 4) then (0.25, 0.5, 1): a ratio of 4
lesson4-practice-light-falls-off-as-one-over-r-squared-3 = { $v1 } then { $v2 }: a ratio of { $ratio }
lesson4-practice-hint-or = ; or
lesson4-frequency-Flat-name = flat
lesson4-frequency-Gouraud-name = Gouraud
lesson4-frequency-Phong-name = Phong
lesson4-checks-point-a = point A (light and eye straight above)
lesson4-checks-point-b = point B (light at 37° from n)
lesson4-checks-point-c = point C (tilted normal)
