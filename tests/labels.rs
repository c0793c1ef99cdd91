//! Labels never collide: every lesson, run on several models and sizes (odd and small ones
//! too), places its labels so that no two overlap, none covers the marker it names and none
//! leaves its image. The overlays hand their placements to `placement::recording`; a failure
//! names the lesson, the image file, the labels and their rectangles.

use std::path::PathBuf;

use tutor::lesson::{Picture, RunContext};
use tutor::lessons;
use tutor::placement::{recording, Sheet};

/// Where `sheet`'s picture sits inside `img`, if it is there pixel for pixel.
fn find_in(sheet: &Sheet, img: &image::RgbaImage) -> Option<(u32, u32)> {
    let (sw, sh) = sheet.image.dimensions();
    let (w, h) = img.dimensions();
    if sw > w || sh > h {
        return None;
    }
    let probes: Vec<(u32, u32)> =
        [(0, 0), (sw / 2, sh / 2), (sw - 1, sh - 1), (sw / 3, sh / 4), (sw - 1, 0), (0, sh - 1)]
            .into_iter()
            .chain(sheet.labels.iter().map(|l| {
                let (x, y) = ((l.area.x0 + l.area.x1) / 2.0, (l.area.y0 + l.area.y1) / 2.0);
                ((x.max(0.0) as u32).min(sw - 1), (y.max(0.0) as u32).min(sh - 1))
            }))
            .collect();
    for oy in 0..=h - sh {
        for ox in 0..=w - sw {
            if probes.iter().all(|&(x, y)| img.get_pixel(ox + x, oy + y) == sheet.image.get_pixel(x, y))
                && sheet
                    .image
                    .enumerate_rows()
                    .all(|(y, mut row)| row.all(|(x, _, p)| img.get_pixel(ox + x, oy + y) == p))
            {
                return Some((ox, oy));
            }
        }
    }
    None
}

/// Runs every lesson with `ctx` and returns one line per problem found.
fn problems(ctx: &RunContext, what: &str) -> Vec<String> {
    let mut out = Vec::new();
    for lesson in lessons::all() {
        let (run, sheets) = recording(|| lesson.run(&ctx.for_lesson(lesson)));
        let run = match run {
            Ok(run) => run,
            Err(e) => {
                out.push(format!("{what}: {} does not run: {e:#}", lesson.id()));
                continue;
            }
        };
        assert!(!sheets.is_empty() || run.figures.is_empty(), "{}: no overlay was recorded", lesson.id());
        for sheet in &sheets {
            let found = sheet.problems();
            if found.is_empty() {
                continue;
            }
            let file = run
                .figures
                .iter()
                .find_map(|f| match &f.picture {
                    Picture::Png(img) => {
                        find_in(sheet, img).map(|(x, y)| format!("{} at ({x}, {y})", f.file))
                    }
                    Picture::Gif(_) => None,
                })
                .unwrap_or_else(|| "an image not found in any PNG (a GIF frame or a scaled one)".into());
            for p in found {
                out.push(format!(
                    "{what}: {}: {file}, overlay {}×{} made at {}: {p}",
                    lesson.id(),
                    sheet.size.0,
                    sheet.size.1,
                    sheet.made_at
                ));
            }
        }
    }
    out
}

fn assert_no_collisions(ctx: RunContext, what: &str) {
    let found = problems(&ctx, what);
    assert!(found.is_empty(), "{} label problems:\n{}", found.len(), found.join("\n"));
}

fn asset(name: &str) -> PathBuf {
    RunContext::default().assets.join(name)
}

#[test]
fn labels_do_not_collide_with_the_default_inputs() {
    assert_no_collisions(RunContext::default(), "default inputs");
}

#[test]
fn labels_do_not_collide_at_97x61() {
    assert_no_collisions(RunContext { size: Some((97, 61)), ..RunContext::default() }, "97x61");
}

#[test]
fn labels_do_not_collide_at_333x250() {
    assert_no_collisions(RunContext { size: Some((333, 250)), ..RunContext::default() }, "333x250");
}

#[test]
fn labels_do_not_collide_on_the_torus_at_160x120() {
    let ctx = RunContext { model: Some(asset("torus.obj")), size: Some((160, 120)), ..RunContext::default() };
    assert_no_collisions(ctx, "torus.obj 160x120");
}

#[test]
fn labels_do_not_collide_on_the_cube_at_1024x768() {
    let ctx = RunContext { model: Some(asset("cube.obj")), size: Some((1024, 768)), ..RunContext::default() };
    assert_no_collisions(ctx, "cube.obj 1024x768");
}

#[test]
#[ignore = "needs the GAMES101 data in TUTOR_GAMES101_DIR"]
fn labels_do_not_collide_on_spot() {
    let dir = PathBuf::from(std::env::var_os("TUTOR_GAMES101_DIR").expect("set TUTOR_GAMES101_DIR"));
    let ctx = RunContext {
        model: Some(dir.join("spot_triangulated_good.obj")),
        texture: Some(dir.join("spot_texture.png")),
        height_map: Some(dir.join("hmap.jpg")),
        ..RunContext::default()
    };
    assert_no_collisions(ctx, "Spot");
}

#[test]
fn a_sheet_reports_two_overlapping_labels() {
    use glam::Vec2;
    use tutor::overlay::{Anchor, Overlay};
    // text_box at one place twice: the second moves down a line, so nothing overlaps.
    let (_, sheets) = recording(|| {
        let mut o = Overlay::blank(200, 100, [0, 0, 0], 1.0);
        o.text_box(10.0, 10.0, "first", [255; 4]);
        o.text_box(10.0, 10.0, "second", [255; 4]);
        o.point(Vec2::new(100.0, 50.0), 4.0, tutor::overlay::Style::MARK);
        o.label(Vec2::new(100.0, 50.0), "a point", Anchor::Centre);
        o.into_image()
    });
    assert_eq!(sheets.len(), 1);
    let s = &sheets[0];
    assert_eq!(s.labels.len(), 3);
    assert!(s.problems().is_empty(), "{:?}", s.problems());
    assert!(s.labels[1].area.y0 >= s.labels[0].area.y1 - 0.5, "{:?}", s.labels);
    // The centred label named the point under it and moved off it.
    assert_eq!(s.labels[2].names.len(), 1);
    assert!(!s.labels[2].area.overlaps(&s.labels[2].names[0]));
    // A forged overlap is reported with both texts.
    let mut forged = s.clone();
    forged.labels[1].area = forged.labels[0].area;
    let p = forged.problems();
    assert_eq!(p.len(), 1, "{p:?}");
    assert!(
        p[0].contains("\"first\"") && p[0].contains("\"second\"") && p[0].contains("overlap"),
        "{}",
        p[0]
    );
}
