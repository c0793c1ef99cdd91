lesson8-title = Antialiasing: supersampling and multisampling
lesson8-formula-8_1-meaning = Where a pixel is sampled: one sample at the centre (½, ½), or N = n² on a grid, or a rotated grid whose samples each have a row and a column of their own. Each sample is covered or not by the same edge functions as lesson 2's centre.
lesson8-formula-8_2-meaning = The resolve: the pixel shows the mean of its samples, a box filter over the pixel. An edge pixel k of whose N samples a triangle covers gets k/N of its colour.
lesson8-formula-8_3-meaning = Multisampling keeps coverage and depth per sample but runs the shader once per pixel for each triangle that covers any of its samples: about N times cheaper than SSAA inside triangles, the same on edges, but detail inside a triangle (textures, highlights) is sampled once per pixel.
lesson8-formula-8_4-meaning = Each sample has its own depth and colour: the triangle behind wins the samples the one in front does not cover. One depth per pixel instead leaves those samples black.
lesson8-summary = Antialiasing smooths the staircase a single sample per pixel makes of every edge. Lesson 2 tests coverage at one point, the pixel centre, so a pixel is either inside a triangle or not, and an edge becomes jaggies. Supersampling (SSAA) tests N points of each pixel (8.1), each with its own depth test and colour (8.4), and shows their mean (8.2): an edge pixel gets k/N of the triangle's colour. Multisampling (MSAA) keeps coverage and depth per sample but shades once per pixel and triangle (8.3), which costs about one shade a pixel instead of N. A depth buffer of one value per pixel, the usual first attempt at the course's Assignment 2, leaves a black seam along edges that cross another triangle.
lesson8-step-1 = Choose a pattern of N sample positions inside the pixel: a 2×2 grid as the course's Assignment 2, a rotated grid, or 4×4 (8.1).
lesson8-step-2 = Keep a colour and a depth for every sample: N·W·H of each, the depths cleared to +∞ (8.4).
lesson8-step-3 = For each triangle and pixel, run lesson 2's inside test at each sample; at a covered sample interpolate z there and run the depth test against that sample's depth (8.4).
lesson8-step-4 = SSAA: shade every sample that passes. MSAA: shade once per pixel and triangle and give the colour to the samples it won (8.3).
lesson8-step-5 = Resolve: each pixel's colour is the mean of its N samples, the background where a sample is uncovered (8.2).
lesson8-look-1 = Figure 1: with one sample a pixel is green, blue or black, and the edges are staircases; with 4 and 16 samples the edge pixels take in-between colours.
lesson8-look-2 = Figure 2: every dot is a sample, filled with the triangle that won it; each pixel's colour is the mean of its dots. The rotated grid puts its 4 samples in 4 different rows and columns.
lesson8-look-3 = Figure 3: SSAA and MSAA give the same edges; inside the triangles MSAA's stripes stay jagged, and the heat map shows 1 shader run per pixel inside, 2 on the edges.
lesson8-look-4 = Figure 4: with one depth per pixel the green edge over the blue triangle is lined with dark pixels; with a depth per sample it blends into the blue.

lesson8-run-run-1 = lesson 8 draws close-ups of the scene and needs at least 16×16 pixels; try --size 140x140
lesson8-run-run-2 = the course's Assignment 2: a green triangle at z = −2 in front of a blue one at z = −5
lesson8-run-run-3 = { $v1 }×{ $v2 } pixels

lesson8-figures-jaggies-1 = red square: the close-ups
lesson8-figures-jaggies-2 = 1 sample, { $v1 }×{ $v2 }
lesson8-figures-jaggies-3 = 1 sample: { $v1 } colours, jaggies
lesson8-figures-jaggies-4 = 2×2 SSAA: { $v1 } colours
lesson8-figures-jaggies-5 = 4×4 SSAA: { $v1 } colours
lesson8-figures-jaggies-6 = Jaggies, and supersampling that smooths them
lesson8-figures-jaggies-7 = The course's Assignment 2: a green triangle in front of a blue one, { $v1 }×{ $v2 } pixels. With one sample at each pixel centre a pixel is all green, all blue or black, so an edge becomes a staircase (jaggies). Supersampling takes N samples per pixel (8.1), each with its own depth test (8.4), and the pixel shows their mean (8.2): a pixel the edge crosses gets a mix, k/N of one colour. The close-ups are columns { $x0 }–{ $x1 } and rows { $y0 }–{ $y1 } (y up), ×{ $ZOOM } with the pixel grid; they show { $v8 }, { $v9 } and { $v10 } distinct colours with 1, 4 and 16 samples.
lesson8-figures-jaggies-8 = distinct colours in the close-up, 1 / 4 / 16 samples
lesson8-figures-jaggies-9 = shader runs, 1 / 4 / 16 samples (SSAA)
lesson8-figures-patterns-1 = { $name }: close-up pixels of mixed samples
lesson8-figures-patterns-2 = { $name }: { $edge_pixels } mixed pixels
lesson8-figures-patterns-3 = dot: a sample, filled by the triangle that won its depth test:
lesson8-figures-patterns-4 = green = the front triangle, blue = the back one; white ring: no triangle
lesson8-figures-patterns-5 = Sample patterns on the pixel grid
lesson8-figures-patterns-6 = Pixels { $x0 }–{ $x1 } × { $y0 }–{ $y1 } of figure 1 (y up), ×{ $zoom }, around the green triangle's right corner over the blue one; each pixel is the mean of its samples (8.2), and a mixed pixel is one whose samples saw different things. One sample at the centre decides a whole pixel. The 2×2 grid (the course's Assignment 2) sits at ((a + ½)/2, (b + ½)/2) (8.1); a near-horizontal edge crosses its samples two at a time, so it has only 3 levels. Direct3D's rotated grid gives each of its 4 samples a row and a column of its own: 5 levels for any edge near horizontal or vertical, at the same cost. The 4×4 grid has 17 levels and costs 16 depth tests a pixel.
lesson8-figures-msaa-1 = SSAA 4×: shaded at each sample
lesson8-figures-msaa-2 = MSAA 4×: shaded once per pixel and triangle
lesson8-figures-msaa-3 = shader runs
lesson8-figures-msaa-4 = MSAA: shader runs per pixel (8.3)
lesson8-figures-msaa-5 = |SSAA − MSAA|
lesson8-figures-msaa-6 = difference, max over RGB
lesson8-figures-msaa-7 = SSAA against MSAA: coverage per sample, one shade per pixel
lesson8-figures-msaa-8 = Both with Direct3D's 4 rotated-grid samples and a depth test at each (8.4); the shader draws diagonal stripes about 2 pixels wide inside each triangle. SSAA runs the shader at every covered sample: { $s_total } runs for the whole image. MSAA tests coverage and depth per sample but runs the shader once per pixel and triangle, at the first sample the triangle covers, and gives that colour to all the samples it won (8.3): { $m_total } runs, { $v3 }× fewer. The triangles' edges come out the same (the heat map: 1 run inside a triangle, 2 where an edge splits a pixel); the stripes' edges inside stay jagged, since one shade per pixel is one sample of the shading. With the course's flat colours SSAA and MSAA differ by at most { $v4 } over the image; with the stripes by up to { $v5 }.
lesson8-figures-msaa-9 = shader runs, SSAA 4×
lesson8-figures-msaa-10 = shader runs, MSAA 4×
lesson8-figures-msaa-11 = max |SSAA − MSAA|, flat colours
lesson8-figures-msaa-12 = max |SSAA − MSAA|, stripes
lesson8-figures-black-edges-1 = red ring: pixel { $px }, green on { $k } of 4 samples
lesson8-figures-black-edges-2 = one depth per pixel: black edge ✗
lesson8-figures-black-edges-3 = a depth per sample (8.4) ✓
lesson8-figures-black-edges-4 = The black edge of a per-pixel depth buffer
lesson8-figures-black-edges-5 = A common first attempt at Assignment 2 keeps one depth per pixel: each triangle, drawn alone with 2×2 samples, paints k/4 of its colour into the pixels it partly covers and writes its depth there. Where the green triangle's edge crosses the blue one, the blue triangle behind then fails the pixel's depth test, so the part of the pixel green does not cover stays black: a dark seam along the edge (left). Keeping a colour and a depth per sample (8.4) and averaging at the end (8.2) mixes green with the blue behind it (right). At pixel { $px }, green covers { $k } of 4 samples and blue the rest: per pixel { $v3 }, per sample { $v4 } (mean RGB).
lesson8-figures-black-edges-6 = seam pixel
lesson8-figures-black-edges-7 = { $px }, green covers { $k } of 4
lesson8-figures-black-edges-8 = its mean RGB, one depth per pixel
lesson8-figures-black-edges-9 = its mean RGB, a depth per sample

lesson8-checks-an_edge_pixel_is_covered_by_k_of_its_n_samples-about = (8.1) an edge at x = 0.3 of a pixel covers 0 of 1, 2 of 4 (2×2), 4 of 16 (4×4) and 1 of 4 (rotated) samples
lesson8-checks-a_sample_sees_what_lies_at_its_own_position-about = (8.1) a single sample at (0.2, 0.7) sees a small triangle around (3.2, 2.7) in pixel (3, 2); the centre does not
lesson8-checks-the_pixel_is_the_mean_of_its_samples-about = (8.2) red left of x = 0.3 and blue right of it, 4×4 samples: the pixel is (0.25, 0, 0.75)
lesson8-checks-supersampled_coverage_approaches_the_triangle_area-about = (8.2) the summed coverage of a triangle of area 287.3 px² is within 0.5% of it with 4×4 samples
lesson8-checks-msaa_shades_once_per_pixel_and_triangle-about = (8.3) a 16×16 quad of two triangles with 4×4 samples: SSAA shades 4096 times, MSAA 256 + 16 = 272
lesson8-checks-msaa_equals_ssaa_for_flat_colours_but_not_for_stripes-about = (8.3) on Assignment 2 MSAA and SSAA agree to 1e-6 with flat colours and differ by > 0.1 with stripes
lesson8-checks-a_depth_per_sample_leaves_no_black_edge-about = (8.4) where green covers k of 4 samples over blue: per sample (k·G + (4 − k)·B)/4, per pixel only k·G/4
lesson8-checks-an-edge-pixel-is-covered-by-k-of-its-n-samples-1 = a 1×1 image whose left 0.3 is covered (edge at screen x = 0.3); patterns: centre, 2×2, 4×4, rotated grid
lesson8-checks-an-edge-pixel-is-covered-by-k-of-its-n-samples-2 = 0 of 1 (x = 0.5), 2 of 4 (x = 0.25), 4 of 16 (x = 0.125), 1 of 4 (x = 0.125 of 0.125, 0.375, 0.625, 0.875)
lesson8-checks-an-edge-pixel-is-covered-by-k-of-its-n-samples-3 = sample s of pixel (i, j) is at (i + s_x, j + s_y) (8.1): the scene moves by (0.5 − s) pixels so that the pixel centre lands on the sample; a shift of s − 0.5 covers the mirrored samples
lesson8-checks-a-sample-sees-what-lies-at-its-own-position-1 = 8×8 image, a triangle (3.05, 2.6), (3.35, 2.6), (3.2, 2.85) in screen pixels
lesson8-checks-a-sample-sees-what-lies-at-its-own-position-2 = the sample at (0.2, 0.7) covers pixel (3, 2) only; the centre sample covers nothing
lesson8-checks-a-sample-sees-what-lies-at-its-own-position-3 = sample (0.2, 0.7) covers { $hits }; the centre { $centre_hits } pixels
lesson8-checks-a-sample-sees-what-lies-at-its-own-position-4 = the shift must be (0.5 − s_x, 0.5 − s_y) pixels, in NDC 2·(0.5 − s)/W and 2·(0.5 − s)/H, times w in clip space
lesson8-checks-the-pixel-is-the-mean-of-its-samples-1 = 1×1 image: red left of x = 0.3, blue right of it; 4×4 samples
lesson8-checks-the-pixel-is-the-mean-of-its-samples-2 = all 16 samples covered; (4·red + 12·blue)/16 = (0.250, 0.000, 0.750)
lesson8-checks-the-pixel-is-the-mean-of-its-samples-3 = { $v1 } covered; ({ $x }, { $y }, { $z })
lesson8-checks-the-pixel-is-the-mean-of-its-samples-4 = (8.2) the pixel is the mean of its samples: sum the N sample colours and divide by N
lesson8-checks-supersampled-coverage-approaches-the-triangle-area-1 = a triangle (3.3, 4.1), (29.7, 9.9), (11.2, 27.6) on a 32×32 image, area { $area } px²
lesson8-checks-supersampled-coverage-approaches-the-triangle-area-2 = Σ coverage with 4×4 samples = { $area } ± 0.5%
lesson8-checks-supersampled-coverage-approaches-the-triangle-area-3 = 1 sample: { $one } pixels; 4×4: { $sixteen } ({ $v3 }% off)
lesson8-checks-supersampled-coverage-approaches-the-triangle-area-4 = the summed mean coverage (8.2) is a Riemann sum of the triangle's area; a large error means samples outside the pixel or counted twice
lesson8-checks-msaa-shades-once-per-pixel-and-triangle-1 = a quad of two triangles filling a 16×16 image, split along the diagonal y = x; 4×4 samples
lesson8-checks-msaa-shades-once-per-pixel-and-triangle-2 = SSAA 256·16 = 4096 shader runs; MSAA 256 + 16 = 272 (one per pixel, two on the 16 diagonal pixels)
lesson8-checks-msaa-shades-once-per-pixel-and-triangle-3 = SSAA { $ssaa }, MSAA { $msaa }
lesson8-checks-msaa-shades-once-per-pixel-and-triangle-4 = (8.3) MSAA runs the shader once per pixel for each triangle that won one of its samples, and copies the colour
lesson8-checks-msaa-equals-ssaa-for-flat-colours-but-not-for-stripes-1 = Assignment 2's triangles at 140×140, Direct3D's 4 rotated-grid samples
lesson8-checks-msaa-equals-ssaa-for-flat-colours-but-not-for-stripes-2 = max |SSAA − MSAA| ≤ 1e-6 with flat colours, > 0.1 with diagonal stripes about 2 pixels wide
lesson8-checks-msaa-equals-ssaa-for-flat-colours-but-not-for-stripes-3 = flat { $flat }, stripes { $striped }
lesson8-checks-msaa-equals-ssaa-for-flat-colours-but-not-for-stripes-4 = with one colour per triangle, shading once per pixel loses nothing (8.3); stripes finer than a pixel need a shade per sample
lesson8-checks-a-depth-per-sample-leaves-no-black-edge-1 = Assignment 2 at 140×140, 2×2 samples; pixel ({ $x }, { $y }), where green covers { $k } of 4 samples and blue the rest
lesson8-checks-a-depth-per-sample-leaves-no-black-edge-2 = per sample { $v1 } = ({ $k }·G + { $v3 }·B)/4; per pixel { $v4 } = { $k }·G/4
lesson8-checks-a-depth-per-sample-leaves-no-black-edge-3 = per sample { $v1 }, per pixel { $v2 }
lesson8-checks-a-depth-per-sample-leaves-no-black-edge-4 = (8.4) keep a depth and a colour for each sample; the blue samples green does not cover must pass their own depth test
