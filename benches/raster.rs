//! Rasterizer throughput at 700×700 (the GAMES101 framework's window size): the fill rate of a
//! full-screen quad in both interpolation modes (pixels per second), and triangles per second
//! of a dense mesh (the UV sphere, 2208 triangles) through the vertex stage and the draw, and
//! the five GAMES101 shaders on Spot (with `TUTOR_GAMES101_DIR`) on one thread and two, and
//! the cost against pixels (Spot, 0.5 to 33 Mpx) and against triangles (2k to 1M).
//!
//! `cargo bench --bench raster`; each iteration clears depth and ids, as a frame would, and
//! reuses the draw's scratch memory.

use std::path::Path;
use tutor::Reference;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use glam::{Vec3, Vec4};

use tutor::games101::{render, render_into, render_into_threads, Frame, Inputs, Shader};
use tutor::pipeline::{fit_to_radius, triangles, vertex_stage, Camera, Matrices};
use tutor::{
    draw, draw_with, ClipVertex, DrawScratch, Framebuffer, Interpolation, Mesh, RasterSettings, Varyings,
};

const SIZE: u32 = 700;

/// Clears what a frame clears: depth to +∞ and ids to −1.
fn clear(fb: &mut Framebuffer) {
    fb.depth.fill(f32::INFINITY);
    fb.id.fill(-1);
}

/// Two triangles covering the whole image, w = 1, with an attr per corner.
fn full_screen_quad() -> [[ClipVertex; 3]; 2] {
    let corner = |x: f32, y: f32| ClipVertex {
        p_clip: Vec4::new(x, y, 0.0, 1.0),
        varyings: Varyings { attr: Vec4::new(x, y, 0.0, 1.0), ..Default::default() },
    };
    let (a, b, c, d) = (corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0));
    [[a, b, c], [a, c, d]]
}

fn fill_rate(c: &mut Criterion) {
    let quad = full_screen_quad();
    let mut fb = Framebuffer::new(SIZE, SIZE);
    let mut scratch = DrawScratch::default();
    let mut group = c.benchmark_group("fill_rate_700x700_quad");
    group.throughput(Throughput::Elements(SIZE as u64 * SIZE as u64));
    for mode in [Interpolation::Naive, Interpolation::PerspectiveCorrect] {
        let settings = RasterSettings { interpolation: mode, ..Default::default() };
        group.bench_with_input(
            BenchmarkId::new("flat", format!("{mode:?}")),
            &settings,
            |bench, settings| {
                bench.iter(|| {
                    clear(&mut fb);
                    draw_with(&Reference, &mut fb, &mut scratch, quad, settings, |_| Vec3::new(0.8, 0.6, 0.2))
                })
            },
        );
    }
    group.finish();
}

fn mesh_triangles(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/sphere.obj");
    let mesh = Mesh::load(&path).expect("assets/sphere.obj loads");
    // `fit_to_radius` sizes the sphere around the mesh's bounding box, √3 times the unit
    // sphere's radius: 2.2 gives a sphere of radius 1.27, which seen from 3.35 away with a 45°
    // field of view (half-height 1.39) fills most of the 700×700 view.
    let camera = Camera::looking_at_origin(Vec3::new(0.0, 1.5, 3.0));
    let m = Matrices::new(fit_to_radius(&mesh, 2.2), &camera, 1.0);
    let mut fb = Framebuffer::new(SIZE, SIZE);
    let settings = RasterSettings::default();
    let shade = |frag: &tutor::Fragment| frag.varyings.normal.normalize_or_zero() * 0.5 + Vec3::splat(0.5);
    let once = draw(&Reference, &mut fb, triangles(&mesh, &vertex_stage(&mesh, &m)), &settings, shade);
    let covered = fb.covered_count() as f64 / (SIZE * SIZE) as f64;
    eprintln!(
        "sphere: {} triangles, {} drawn fragments, {} shaded, {:.0}% of the pixels covered",
        once.triangles,
        once.fragments,
        once.shaded,
        covered * 100.0
    );
    assert!(covered > 0.5, "the sphere should fill the view");
    let mut scratch = DrawScratch::default();
    let mut group = c.benchmark_group("mesh_700x700");
    // A frame takes tens of milliseconds: 20 samples need more than the default 3 s.
    group.measurement_time(std::time::Duration::from_secs(8));
    group.throughput(Throughput::Elements(mesh.triangles.len() as u64));
    group.bench_function(BenchmarkId::new("sphere_normal_shader", mesh.triangles.len()), |bench| {
        bench.iter(|| {
            clear(&mut fb);
            let vertices = vertex_stage(&mesh, &m);
            draw_with(&Reference, &mut fb, &mut scratch, triangles(&mesh, &vertices), &settings, shade)
        })
    });
    group.finish();
}

/// The five GAMES101 shaders on Spot at 700×700, milliseconds per frame (render only: the
/// files are loaded once, and each frame reuses the last one's memory, as an interactive
/// renderer would). Needs `TUTOR_GAMES101_DIR`; skipped without it.
fn games101_shaders(c: &mut Criterion) {
    let Some(dir) = std::env::var_os("TUTOR_GAMES101_DIR").map(std::path::PathBuf::from) else {
        eprintln!("games101: TUTOR_GAMES101_DIR is not set; skipping the Spot benchmarks");
        return;
    };
    let mesh = Mesh::load(&dir.join("spot_triangulated_good.obj")).expect("Spot loads");
    let texture = tutor::Texture::load(&dir.join("spot_texture.png")).expect("texture loads");
    let height_map = tutor::Texture::load(&dir.join("hmap.jpg")).expect("height map loads");
    let inputs = Inputs { mesh: &mesh, texture: Some(&texture), height_map: Some(&height_map) };
    let frame = Frame::default();
    let mut group = c.benchmark_group("games101_spot_700x700");
    for shader in Shader::ALL {
        let mut rendered = render(shader, inputs, &frame).unwrap();
        group.bench_function(shader.name(), |bench| {
            bench.iter(|| render_into(shader, inputs, &frame, &mut rendered).unwrap())
        });
    }
    group.finish();
    // The same frames drawn in tiles on two threads.
    let mut group = c.benchmark_group("games101_spot_700x700_2threads");
    for shader in Shader::ALL {
        let mut rendered = render(shader, inputs, &frame).unwrap();
        group.bench_function(shader.name(), |bench| {
            bench.iter(|| render_into_threads(shader, inputs, &frame, 2, &mut rendered).unwrap())
        });
    }
    group.finish();
    // Cost against pixels: Spot with the phong shader from 0.5 to 33 megapixels, one thread
    // and two.
    let mut group = c.benchmark_group("pixels_spot_phong");
    group.sample_size(10);
    for (w, h) in [(707, 707), (1414, 1414), (2828, 2828), (7680, 4320)] {
        let frame = Frame { width: w, height: h, ..Frame::default() };
        let mut rendered = render(Shader::Phong, inputs, &frame).unwrap();
        group.throughput(Throughput::Elements(w as u64 * h as u64));
        for threads in [1, 2] {
            let id = BenchmarkId::new(format!("{threads}thread"), w as u64 * h as u64);
            group.bench_function(id, |bench| {
                bench.iter(|| {
                    render_into_threads(Shader::Phong, inputs, &frame, threads, &mut rendered).unwrap()
                })
            });
        }
    }
    group.finish();
}

/// Cost against triangles: the bumpy sphere of `tutor::dense` at 2k, 20k, 200k and 1M
/// triangles, 700×700, the phong shader, one thread and two: the vertex stage and the draw
/// (the mesh is made once, outside the timing).
fn triangles_700x700(c: &mut Criterion) {
    let mut group = c.benchmark_group("triangles_700x700_phong");
    group.sample_size(10);
    for n in [2_000, 20_000, 200_000, 1_000_000] {
        let mesh = tutor::dense::bumpy_sphere(n);
        let inputs = Inputs { mesh: &mesh, texture: None, height_map: None };
        let frame = Frame::default();
        let mut rendered = render(Shader::Phong, inputs, &frame).unwrap();
        group.throughput(Throughput::Elements(mesh.triangles.len() as u64));
        for threads in [1, 2] {
            let id = BenchmarkId::new(format!("{threads}thread"), n);
            group.bench_function(id, |bench| {
                bench.iter(|| {
                    render_into_threads(Shader::Phong, inputs, &frame, threads, &mut rendered).unwrap()
                })
            });
        }
    }
    group.finish();
}

fn config() -> Criterion {
    Criterion::default()
        .sample_size(20)
        .warm_up_time(std::time::Duration::from_secs(1))
        .measurement_time(std::time::Duration::from_secs(3))
}

criterion_group! { name = benches; config = config(); targets = fill_rate, mesh_triangles, games101_shaders, triangles_700x700 }
criterion_main!(benches);
