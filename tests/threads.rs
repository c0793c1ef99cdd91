//! The tiled draw on several threads makes the same bits as on one: colour, depth, ids and
//! counts, for every shader, both interpolations, frames whose last tile is partial, ties in
//! the depth test, and `tutor raster`'s buffers.

use std::path::{Path, PathBuf};

use glam::{Vec3, Vec4};
use tutor::games101::{render_threads, Frame, Inputs, Rendered, Shader};
use tutor::raster::{clear_and_draw_threads, ByIndex};
use tutor::raster_cmd::{rasterize_threads, Rasterized};
use tutor::scene_file::SceneFile;
use tutor::{draw, draw_threads, ClipVertex, DrawScratch, Framebuffer, Interpolation, Mesh, RasterSettings};
use tutor::{Reference, Texture, Varyings};

/// The thread counts the issue asks for: one, two, an odd number, and more than the cores.
const THREADS: [usize; 4] = [1, 2, 3, 7];

fn asset(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets").join(name)
}

/// Every number of a framebuffer as bits, so that −0, NaN and ∞ compare exactly.
fn bits(fb: &Framebuffer) -> (Vec<[u32; 3]>, Vec<u32>, Vec<i32>) {
    let color = fb.color.iter().map(|c| c.to_array().map(f32::to_bits)).collect();
    let depth = fb.depth.iter().map(|z| z.to_bits()).collect();
    (color, depth, fb.id.clone())
}

fn assert_same_frames(what: &str, one: &Rendered, other: &Rendered, threads: usize) {
    assert_eq!(one.stats, other.stats, "{what}: stats with {threads} threads");
    assert_eq!(one.bad_normals, other.bad_normals, "{what}: bad normals with {threads} threads");
    let (a, b) = (bits(&one.framebuffer), bits(&other.framebuffer));
    let first = (0..a.1.len()).find(|&i| a.0[i] != b.0[i] || a.1[i] != b.1[i] || a.2[i] != b.2[i]);
    assert!(first.is_none(), "{what}: with {threads} threads pixel {first:?} differs from one thread");
}

/// Renders every shader in both interpolations at `frames` with 1, 2, 3 and 7 threads.
fn every_shader_is_the_same_on_every_thread_count(inputs: Inputs, frames: &[Frame]) {
    for frame in frames {
        for interpolation in [Interpolation::Naive, Interpolation::PerspectiveCorrect] {
            let frame = Frame { interpolation, ..*frame };
            for shader in Shader::ALL {
                let what = format!("{} {}x{} {interpolation:?}", shader.name(), frame.width, frame.height);
                let one = render_threads(shader, inputs, &frame, 1).unwrap();
                assert!(one.framebuffer.covered_count() > 1000, "{what}: the model should be in view");
                for threads in THREADS {
                    let other = render_threads(shader, inputs, &frame, threads).unwrap();
                    assert_same_frames(&what, &one, &other, threads);
                }
            }
        }
    }
}

#[test]
fn every_shader_on_the_sphere_is_the_same_on_1_2_3_and_7_threads() {
    let mesh = Mesh::load(&asset("sphere.obj")).unwrap();
    let texture = Texture::load(&asset("bricks.png")).unwrap();
    let height_map = Texture::load(&asset("bricks_height.png")).unwrap();
    let inputs = Inputs { mesh: &mesh, texture: Some(&texture), height_map: Some(&height_map) };
    // 250 rows: 15 full tiles and a partial one of 10 rows.
    let odd = Frame { width: 333, height: 250, angle: 37.0, ..Frame::default() };
    every_shader_is_the_same_on_every_thread_count(inputs, &[Frame::default(), odd]);
}

#[test]
#[ignore = "needs TUTOR_GAMES101_DIR"]
fn every_shader_on_spot_is_the_same_on_1_2_3_and_7_threads() {
    let dir = PathBuf::from(std::env::var_os("TUTOR_GAMES101_DIR").expect("set TUTOR_GAMES101_DIR"));
    let mesh = Mesh::load(&dir.join("spot_triangulated_good.obj")).unwrap();
    let texture = Texture::load(&dir.join("spot_texture.png")).unwrap();
    let height_map = Texture::load(&dir.join("hmap.jpg")).unwrap();
    let inputs = Inputs { mesh: &mesh, texture: Some(&texture), height_map: Some(&height_map) };
    let odd = Frame { width: 333, height: 250, angle: 37.0, ..Frame::default() };
    every_shader_is_the_same_on_every_thread_count(inputs, &[Frame::default(), odd]);
}

/// A clip-space vertex at (x, y), NDC depth 0 (so every fragment of every triangle has depth
/// exactly 0: a tie), w = 1, attr (k, 0, 0, 0).
fn flat(x: f32, y: f32, k: f32) -> ClipVertex {
    ClipVertex {
        p_clip: Vec4::new(x, y, 0.0, 1.0),
        varyings: Varyings { attr: Vec4::new(k, 0.0, 0.0, 0.0), ..Default::default() },
    }
}

/// Overlapping triangles all at depth 0 across many tiles, both windings, a few slivers.
fn tied_triangles() -> Vec<[ClipVertex; 3]> {
    let mut seed = 12345u64;
    let mut next = move || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 40) as f32 / (1u64 << 24) as f32 * 2.4 - 1.2
    };
    (0..60)
        .map(|k| {
            let k = k as f32;
            [flat(next(), next(), k), flat(next(), next(), k), flat(next(), next(), k)]
        })
        .collect()
}

#[test]
fn depth_ties_keep_the_earliest_triangle_on_every_thread_count() {
    let (w, h) = (211, 157);
    let tris = tied_triangles();
    let settings = RasterSettings::default();
    let shade = |f: &tutor::Fragment| Vec3::new(f.varyings.attr.x / 64.0, f.bary_screen.x, f.bary_screen.y);
    // The expected winner at each pixel: the first triangle that covers it, drawn alone.
    let mut first = vec![-1i32; (w * h) as usize];
    for (k, tri) in tris.iter().enumerate() {
        let mut alone = Framebuffer::new(w, h);
        draw(&Reference, &mut alone, [*tri], &settings, shade);
        for (i, &id) in alone.id.iter().enumerate() {
            if id >= 0 && first[i] < 0 {
                first[i] = k as i32;
            }
        }
    }
    let ties = first.iter().filter(|&&k| k > 0).count();
    assert!(ties > 5000, "only {ties} pixels won by a later triangle than the first");
    let mut one = Framebuffer::new(w, h);
    let stats_one =
        draw_threads(&Reference, &mut one, &mut DrawScratch::default(), tris.clone(), &settings, 1, shade);
    assert_eq!(one.id, first, "one thread: a tie must keep the earlier triangle");
    assert!(stats_one.fragments > stats_one.shaded, "the triangles should overlap");
    for threads in THREADS {
        let mut fb = Framebuffer::new(w, h);
        let mut scratch = DrawScratch::default();
        // Twice with the same scratch: the second frame must not see the first.
        for _ in 0..2 {
            fb.clear();
            let stats =
                draw_threads(&Reference, &mut fb, &mut scratch, tris.clone(), &settings, threads, shade);
            assert_eq!(stats, stats_one, "{threads} threads");
            assert_eq!(fb.id, first, "{threads} threads: a tie must keep the earlier triangle");
            assert_eq!(bits(&fb), bits(&one), "{threads} threads");
        }
    }
}

/// `n` triangles of random clip-space corners: most in view, some across the near plane (cut
/// into several pieces), some beyond it, behind the eye or degenerate.
fn clipped_triangles(n: usize) -> Vec<[ClipVertex; 3]> {
    let mut seed = 777u64;
    let mut next = move |lo: f32, hi: f32| {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        lo + (seed >> 40) as f32 / (1u64 << 24) as f32 * (hi - lo)
    };
    let mut vertex = |k: usize| {
        let w = next(0.2, 3.0);
        let p_clip = Vec4::new(next(-1.3, 1.3) * w, next(-1.3, 1.3) * w, next(-1.4, 1.1) * w, w);
        ClipVertex {
            p_clip,
            varyings: Varyings { attr: Vec4::new(k as f32, next(0.0, 1.0), 0.0, 0.0), ..Default::default() },
        }
    };
    (0..n)
        .map(|k| {
            let mut t = [vertex(k), vertex(k), vertex(k)];
            match k % 13 {
                5 => t[2] = t[1],
                11 => t.iter_mut().for_each(|v| v.p_clip.w = -1.0),
                _ => {}
            }
            t
        })
        .collect()
}

#[test]
fn triangles_prepared_on_every_thread_make_the_frame_of_one_thread() {
    let (w, h) = (203, 141);
    let shade = |f: &tutor::Fragment| Vec3::new(f.varyings.attr.x / 900.0, f.varyings.attr.y, f.bary.z);
    // Many more triangles than threads, fewer than threads, and none.
    for n in [900, 3, 0] {
        let tris = clipped_triangles(n);
        for interpolation in [Interpolation::Naive, Interpolation::PerspectiveCorrect] {
            let settings = RasterSettings { interpolation, ..Default::default() };
            let mut one = Framebuffer::new(w, h);
            let stats_one = draw(&Reference, &mut one, tris.iter().copied(), &settings, shade);
            if n == 900 {
                assert!(stats_one.clipped > 50 && stats_one.skipped() > 50, "{stats_one:?}");
                assert!(one.covered_count() > 10_000, "{} covered", one.covered_count());
            }
            for threads in THREADS {
                let mut fb = Framebuffer::new(w, h);
                let mut scratch = DrawScratch::default();
                let mut bytes = Vec::new();
                // Twice into a frame left dirty: the draw clears it, and the second frame sees
                // nothing of the first nor takes more memory.
                for _ in 0..2 {
                    fb.clear_color(Vec3::splat(0.25));
                    fb.depth.fill(-3.0);
                    fb.id.fill(77);
                    let tris = ByIndex { count: tris.len(), triangle: |i: usize| tris[i] };
                    let stats = clear_and_draw_threads(
                        &Reference,
                        &mut fb,
                        &mut scratch,
                        tris,
                        &settings,
                        threads,
                        shade,
                    );
                    let what = format!("{n} triangles {interpolation:?} on {threads} threads");
                    assert_eq!(stats, stats_one, "{what}");
                    assert_eq!(fb.id, one.id, "{what}");
                    assert_eq!(bits(&fb), bits(&one), "{what}");
                    bytes.push(scratch.heap_bytes());
                }
                assert_eq!(
                    bytes[0], bytes[1],
                    "{n} triangles on {threads} threads: the second frame's memory"
                );
            }
        }
    }
}

#[test]
fn a_panic_while_preparing_on_any_thread_reaches_the_caller_instead_of_hanging() {
    let tris = clipped_triangles(2000);
    for (threads, bad) in [(2, 1999), (3, 0), (7, 1000)] {
        let drawn = std::panic::catch_unwind(|| {
            let mut fb = Framebuffer::new(64, 64);
            let triangle = |i: usize| if i == bad { panic!("triangle {i} cannot be read") } else { tris[i] };
            let tris = ByIndex { count: tris.len(), triangle };
            clear_and_draw_threads(
                &Reference,
                &mut fb,
                &mut DrawScratch::default(),
                tris,
                &RasterSettings::default(),
                threads,
                |_| Vec3::ONE,
            )
        });
        let message = drawn.expect_err("the panic reaches the caller");
        let message = message.downcast_ref::<String>().map(String::as_str).unwrap_or("");
        assert_eq!(message, format!("triangle {bad} cannot be read"), "{threads} threads");
    }
}

fn raster_bits(r: &Rasterized) -> impl PartialEq + std::fmt::Debug {
    let v4 = |v: &Vec<Vec4>| v.iter().map(|a| a.to_array().map(f32::to_bits)).collect::<Vec<_>>();
    let depth: Vec<u32> = r.depth.iter().map(|z| z.to_bits()).collect();
    let texture = r.texture.as_ref().map(|(n, l)| (v4(n), v4(l)));
    (r.count.clone(), r.id.clone(), depth, v4(&r.attr_persp), v4(&r.attr_noperspective), texture, r.stats)
}

#[test]
fn tutor_raster_buffers_are_the_same_on_every_thread_count() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let scenes = [root.join("assets/scenes/example.json"), root.join("tests/scenes/overlap.json")];
    for path in scenes {
        let scene = SceneFile::load(&path).unwrap();
        let texture = scene.texture.as_ref().map(|t| Texture::load(t).unwrap());
        let one = rasterize_threads(&scene, texture.as_ref(), 1);
        assert!(one.covered() > 0, "{}: something is drawn", path.display());
        assert_eq!(one.count.iter().map(|&c| c as usize).sum::<usize>(), one.stats.fragments);
        for threads in THREADS {
            let other = rasterize_threads(&scene, texture.as_ref(), threads);
            assert_eq!(raster_bits(&one), raster_bits(&other), "{}: {threads} threads", path.display());
        }
    }
}
