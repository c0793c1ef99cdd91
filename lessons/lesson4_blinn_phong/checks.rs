//! The checkpoints of lesson 4: the terms of `src/shading.rs` against numbers worked out by hand,
//! and the properties that pin each formula down. A failing check names the mistake whose
//! numbers the code reproduces (see `mistakes.rs`).

use crate::stages::Reference;
use crate::t;
use glam::Vec3;

use super::mistakes::{diagnose, Term};
use super::scene::Scene;
use crate::lesson::{assets_dir, Checkpoint, Outcome};
use crate::shading::{blinn_phong, blinn_phong_terms, shading_vectors, Light, Material, Terms};

/// The checkpoints, in the order `tutor check lesson4` runs them.
pub fn all() -> Vec<Checkpoint> {
    vec![
        Checkpoint {
            name: "terms_match_hand_computed_values_at_probe_points",
            about: "lesson4-checks-terms_match_hand_computed_values_at_probe_points-about",
            check: terms_match_hand_computed_values_at_probe_points,
        },
        Checkpoint {
            name: "light_behind_the_surface_gives_no_diffuse_or_specular",
            about: "lesson4-checks-light_behind_the_surface_gives_no_diffuse_or_specular-about",
            check: light_behind_the_surface_gives_no_diffuse_or_specular,
        },
        Checkpoint {
            name: "specular_peaks_where_n_equals_h",
            about: "lesson4-checks-specular_peaks_where_n_equals_h-about",
            check: specular_peaks_where_n_equals_h,
        },
        Checkpoint {
            name: "intensity_falls_off_as_one_over_r_squared",
            about: "lesson4-checks-intensity_falls_off_as_one_over_r_squared-about",
            check: intensity_falls_off_as_one_over_r_squared,
        },
        Checkpoint {
            name: "ambient_is_independent_of_the_light_direction",
            about: "lesson4-checks-ambient_is_independent_of_the_light_direction-about",
            check: ambient_is_independent_of_the_light_direction,
        },
        Checkpoint {
            name: "half_vector_is_unit_and_halfway_between_l_and_v",
            about: "lesson4-checks-half_vector_is_unit_and_halfway_between_l_and_v-about",
            check: half_vector_is_unit_and_halfway_between_l_and_v,
        },
        Checkpoint {
            name: "the_course_adds_the_ambient_once_per_light",
            about: "lesson4-checks-the_course_adds_the_ambient_once_per_light-about",
            check: the_course_adds_the_ambient_once_per_light,
        },
        Checkpoint {
            name: "gouraud_loses_the_highlight_between_the_vertices",
            about: "lesson4-checks-gouraud_loses_the_highlight_between_the_vertices-about",
            check: super::frequencies::gouraud_loses_the_highlight_between_the_vertices,
        },
        Checkpoint {
            name: "rendered_sphere_matches_the_formulas_on_the_true_sphere",
            about: "lesson4-checks-rendered_sphere_matches_the_formulas_on_the_true_sphere-about",
            check: rendered_sphere_matches_the_formulas_on_the_true_sphere,
        },
    ]
}

/// One hand-worked configuration: the inputs and the expected terms.
struct Worked {
    name: &'static str,
    p: Vec3,
    n: Vec3,
    eye: Vec3,
    light: Light,
    expected: Terms,
}

/// Compares every channel of every term of `w` with the shared code, with a hint that names
/// the mistake the code reproduces.
fn compare(w: &Worked, ambient_intensity: Vec3, m: &Material) -> Outcome {
    let actual = blinn_phong_terms(&Reference, w.p, w.n, w.eye, &w.light, ambient_intensity, m);
    let mut outcomes = Vec::new();
    for term in [Term::Ambient, Term::Diffuse, Term::Specular] {
        let (a, e) = (term.of(&actual), term.of(&w.expected));
        for (k, channel) in ["R", "G", "B"].iter().enumerate() {
            let fallback =
                t!("lesson4-checks-compare-1", v1 = term.name(), name = crate::i18n::localized(w.name));
            let hint = diagnose(a, e, term, (w.p, w.n, w.eye), &w.light, ambient_intensity, m, &fallback);
            outcomes.push(Outcome::close(
                t!(
                    "lesson4-checks-compare-2",
                    name = crate::i18n::localized(w.name),
                    v2 = term.name(),
                    channel = channel
                ),
                a[k] as f64,
                e[k] as f64,
                1e-5,
                hint,
            ));
        }
    }
    Outcome::all(outcomes)
}

/// Material of the hand-worked points: ka = 0.1, Ia = 2, kd = (0.25, 0.5, 1), ks = 0.5.
fn worked_material(p: f32) -> Material {
    Material { ka: Vec3::splat(0.1), kd: Vec3::new(0.25, 0.5, 1.0), ks: Vec3::splat(0.5), p }
}

/// (4.1)–(4.4) at three points, with the arithmetic written out.
pub fn terms_match_hand_computed_values_at_probe_points() -> Outcome {
    let ia = Vec3::splat(2.0);
    // La = ka·Ia = 0.1·2 = 0.2 at every point.
    let la = Vec3::splat(0.2);
    let kd = Vec3::new(0.25, 0.5, 1.0);

    // Point A, head-on. p = 0, n = (0,0,1), light (0,0,5) with I = 25, eye (0,0,10), p = 10.
    // l = (0,0,1), r² = 25, I/r² = 1, n·l = 1 → Ld = kd·1·1 = (0.25, 0.5, 1).
    // v = (0,0,1), h = (0,0,2)/2 = (0,0,1), n·h = 1 → Ls = ks·1·1^10 = 0.5.
    let a = Worked {
        name: "lesson4-checks-point-a",
        p: Vec3::ZERO,
        n: Vec3::Z,
        eye: Vec3::new(0.0, 0.0, 10.0),
        light: Light { position: Vec3::new(0.0, 0.0, 5.0), intensity: Vec3::splat(25.0) },
        expected: Terms { ambient: la, diffuse: kd, specular: Vec3::splat(0.5) },
    };

    // Point B, light at an angle. p = 0, n = (0,0,1), light (3,0,4) with I = 50, eye (0,0,10), p = 10.
    // r² = 9 + 16 = 25, I/r² = 2, l = (0.6, 0, 0.8), n·l = 0.8 → Ld = kd·2·0.8 = kd·1.6 = (0.4, 0.8, 1.6).
    // v = (0,0,1), l + v = (0.6, 0, 1.8), |l + v|² = 0.36 + 3.24 = 3.6,
    // (n·h)² = 1.8²/3.6 = 3.24/3.6 = 0.9, so (n·h)^10 = 0.9^5 = 0.59049 → Ls = 0.5·2·0.59049 = 0.59049.
    let b = Worked {
        name: "lesson4-checks-point-b",
        p: Vec3::ZERO,
        n: Vec3::Z,
        eye: Vec3::new(0.0, 0.0, 10.0),
        light: Light { position: Vec3::new(3.0, 0.0, 4.0), intensity: Vec3::splat(50.0) },
        expected: Terms { ambient: la, diffuse: kd * 1.6, specular: Vec3::splat(0.59049) },
    };

    // Point C, tilted normal, away from the origin. p = (1,1,1), n = (0, 0.6, 0.8), light (1,5,4)
    // with I = 100, eye (1,1,3), p = 4.
    // light − p = (0, 4, 3), r² = 25, I/r² = 4, l = (0, 0.8, 0.6), n·l = 0.48 + 0.48 = 0.96
    // → Ld = kd·4·0.96 = kd·3.84 = (0.96, 1.92, 3.84).
    // v = (0,0,2)/2 = (0,0,1), l + v = (0, 0.8, 1.6), |l + v|² = 0.64 + 2.56 = 3.2,
    // n·(l + v) = 0.6·0.8 + 0.8·1.6 = 1.76, (n·h)² = 1.76²/3.2 = 3.0976/3.2 = 0.968,
    // (n·h)^4 = 0.968² = 0.937024 → Ls = 0.5·4·0.937024 = 1.874048.
    let c = Worked {
        name: "lesson4-checks-point-c",
        p: Vec3::ONE,
        n: Vec3::new(0.0, 0.6, 0.8),
        eye: Vec3::new(1.0, 1.0, 3.0),
        light: Light { position: Vec3::new(1.0, 5.0, 4.0), intensity: Vec3::splat(100.0) },
        expected: Terms { ambient: la, diffuse: kd * 3.84, specular: Vec3::splat(1.874048) },
    };
    Outcome::all([
        compare(&a, ia, &worked_material(10.0)),
        compare(&b, ia, &worked_material(10.0)),
        compare(&c, ia, &worked_material(4.0)),
    ])
}

/// n·l < 0 → Ld = 0; with the eye behind too (so n·h < 0) → Ls = 0; and l = −v (h undefined)
/// still gives a finite 0, not NaN.
pub fn light_behind_the_surface_gives_no_diffuse_or_specular() -> Outcome {
    let m = worked_material(10.0);
    let ia = Vec3::splat(2.0);
    let light = |x: f32, y: f32, z: f32| Light { position: Vec3::new(x, y, z), intensity: Vec3::splat(50.0) };
    // (light, eye): the light below the surface z = 0 with normal +z.
    let cases = [
        (
            light(3.0, 0.0, -4.0),
            Vec3::new(0.0, 0.0, -10.0),
            t!("lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-1"),
        ),
        (
            light(0.0, 4.0, -3.0),
            Vec3::new(-6.0, 0.0, -8.0),
            t!("lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-2"),
        ),
        (
            light(5.0, 0.0, -0.5),
            Vec3::new(-8.0, 0.0, -6.0),
            t!("lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-3"),
        ),
        (
            light(0.0, 0.0, -5.0),
            Vec3::new(0.0, 0.0, 10.0),
            t!("lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-4"),
        ),
    ];
    let mut outcomes = Vec::new();
    for (l, eye, what) in cases {
        let t = blinn_phong_terms(&Reference, Vec3::ZERO, Vec3::Z, eye, &l, ia, &m);
        let inputs = (Vec3::ZERO, Vec3::Z, eye);
        let hint_d = diagnose(
            t.diffuse,
            Vec3::ZERO,
            Term::Diffuse,
            inputs,
            &l,
            ia,
            &m,
            &t!("lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-5"),
        );
        let hint_s = diagnose(
            t.specular,
            Vec3::ZERO,
            Term::Specular,
            inputs,
            &l,
            ia,
            &m,
            &t!("lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-6"),
        );
        outcomes.push(Outcome::close(
            t!("lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-7", what = what),
            t.diffuse.x as f64,
            0.0,
            0.0,
            hint_d,
        ));
        outcomes.push(Outcome::close(
            t!("lesson4-checks-light-behind-the-surface-gives-no-diffuse-or-specular-8", what = what),
            t.specular.x as f64,
            0.0,
            0.0,
            hint_s,
        ));
    }
    Outcome::all(outcomes)
}

/// Turns n through the plane of l and v in 0.05° steps: Ls peaks where n = h, at ks·I/r².
pub fn specular_peaks_where_n_equals_h() -> Outcome {
    let m = Material { ka: Vec3::ZERO, kd: Vec3::ZERO, ks: Vec3::splat(0.8), p: 50.0 };
    let dir = |deg: f32| Vec3::new(deg.to_radians().sin(), 0.0, deg.to_radians().cos());
    // The light at 60° from +z, 5 away (I = 25, so I/r² = 1); the eye at −20°, 10 away.
    // h bisects them: it is at (60° + (−20°))/2 = 20°.
    let light = Light { position: dir(60.0) * 5.0, intensity: Vec3::splat(25.0) };
    let eye = dir(-20.0) * 10.0;
    let (mut best, mut best_ls) = (f32::NAN, f32::NEG_INFINITY);
    for k in -1798..=1798 {
        let theta = k as f32 * 0.05;
        let ls =
            blinn_phong_terms(&Reference, Vec3::ZERO, dir(theta), eye, &light, Vec3::ZERO, &m).specular.x;
        if ls > best_ls {
            (best, best_ls) = (theta, ls);
        }
    }
    let peak_hint = if (best - 60.0).abs() < 1.0 {
        t!("lesson4-checks-specular-peaks-where-n-equals-h-1")
    } else if (best - 20.0).abs() > 1.0 {
        t!("lesson4-checks-specular-peaks-where-n-equals-h-2")
    } else {
        t!("lesson4-checks-specular-peaks-where-n-equals-h-3")
    };
    let value_hint = if (best_ls / 0.8 - 5.0).abs() < 0.01 {
        t!("lesson4-checks-specular-peaks-where-n-equals-h-4")
    } else if (best_ls / 0.8 - 25.0).abs() < 0.05 {
        t!("lesson4-checks-specular-peaks-where-n-equals-h-5")
    } else if best_ls > 0.8 + 1e-3 {
        t!("lesson4-checks-specular-peaks-where-n-equals-h-6")
    } else {
        t!("lesson4-checks-specular-peaks-where-n-equals-h-7")
    };
    Outcome::all([
        Outcome::close(
            t!("lesson4-checks-specular-peaks-where-n-equals-h-8"),
            best as f64,
            20.0,
            0.051,
            peak_hint,
        ),
        Outcome::close(
            t!("lesson4-checks-specular-peaks-where-n-equals-h-9"),
            best_ls as f64,
            0.8,
            1e-4,
            value_hint,
        ),
    ])
}

/// The light straight above the point at 1, 2, 4, 8: each doubling quarters Ld and Ls.
pub fn intensity_falls_off_as_one_over_r_squared() -> Outcome {
    let m = worked_material(10.0);
    let eye = Vec3::new(0.0, 0.0, 10.0);
    let at = |d: f32| {
        let light = Light { position: Vec3::new(0.0, 0.0, d), intensity: Vec3::splat(16.0) };
        blinn_phong_terms(&Reference, Vec3::ZERO, Vec3::Z, eye, &light, Vec3::ONE, &m)
    };
    let hint = |ratio: f32| {
        if (ratio - 0.5).abs() < 0.01 {
            t!("lesson4-checks-intensity-falls-off-as-one-over-r-squared-1")
        } else if (ratio - 1.0).abs() < 0.01 {
            t!("lesson4-checks-intensity-falls-off-as-one-over-r-squared-2")
        } else {
            t!("lesson4-checks-intensity-falls-off-as-one-over-r-squared-3", ratio = format!("{:.4}", ratio))
        }
    };
    let mut outcomes = Vec::new();
    for d in [1.0, 2.0, 4.0] {
        let (near, far) = (at(d), at(2.0 * d));
        let rd = far.diffuse.x / near.diffuse.x;
        let rs = far.specular.x / near.specular.x;
        outcomes.push(Outcome::close(
            t!("lesson4-checks-intensity-falls-off-as-one-over-r-squared-4", v1 = 2.0 * d, d = d),
            rd as f64,
            0.25,
            1e-5,
            hint(rd),
        ));
        outcomes.push(Outcome::close(
            t!("lesson4-checks-intensity-falls-off-as-one-over-r-squared-5", v1 = 2.0 * d, d = d),
            rs as f64,
            0.25,
            1e-5,
            hint(rs),
        ));
    }
    // Ld·r² = kd·I: at r = 8, Ld = 0.25·16/64 = 0.0625.
    outcomes.push(Outcome::close(
        t!("lesson4-checks-intensity-falls-off-as-one-over-r-squared-6"),
        at(8.0).diffuse.x as f64,
        0.0625,
        1e-6,
        hint(at(8.0).diffuse.x / at(4.0).diffuse.x),
    ));
    Outcome::all(outcomes)
}

/// La = ka·Ia for lights in 26 directions at two distances, two eyes and two normals.
pub fn ambient_is_independent_of_the_light_direction() -> Outcome {
    let m = worked_material(10.0);
    let ia = Vec3::new(2.0, 3.0, 4.0);
    // ka·Ia = 0.1·(2, 3, 4) = (0.2, 0.3, 0.4).
    let expected = Vec3::new(0.2, 0.3, 0.4);
    let mut worst = (0.0f32, String::new(), Vec3::ZERO);
    for n in [Vec3::Z, Vec3::new(0.0, 0.6, 0.8)] {
        for eye in [Vec3::new(0.0, 0.0, 10.0), Vec3::new(3.0, -2.0, -6.0)] {
            for (i, j, k) in
                (-1..=1).flat_map(|i| (-1..=1).flat_map(move |j| (-1..=1).map(move |k| (i, j, k))))
            {
                let d = Vec3::new(i as f32, j as f32, k as f32);
                if d == Vec3::ZERO {
                    continue;
                }
                for dist in [0.5, 7.0] {
                    let light = Light { position: d.normalize() * dist, intensity: Vec3::splat(50.0) };
                    let la = blinn_phong_terms(&Reference, Vec3::ZERO, n, eye, &light, ia, &m).ambient;
                    let err = (la - expected).abs().max_element();
                    // A NaN error counts as the worst.
                    if err > worst.0 || err.is_nan() {
                        worst = (
                            err,
                            t!(
                                "lesson4-checks-ambient-is-independent-of-the-light-direction-1",
                                position = format!("{:.2?}", light.position),
                                n = format!("{:?}", n),
                                eye = format!("{:?}", eye)
                            ),
                            la,
                        );
                    }
                }
            }
        }
    }
    let hint = if worst.2.max_element() == 0.0 {
        t!("lesson4-checks-ambient-is-independent-of-the-light-direction-2")
    } else {
        t!("lesson4-checks-ambient-is-independent-of-the-light-direction-3")
    };
    Outcome::close(
        t!("lesson4-checks-ambient-is-independent-of-the-light-direction-4", v1 = worst.1),
        worst.0 as f64,
        0.0,
        1e-7,
        hint,
    )
}

/// |h| = 1, angle(h, l) = angle(h, v), and h in the plane of l and v.
pub fn half_vector_is_unit_and_halfway_between_l_and_v() -> Outcome {
    let cases = [
        (Vec3::ZERO, Vec3::new(3.0, 0.0, 4.0), Vec3::new(0.0, 0.0, 10.0)),
        (Vec3::new(1.0, -2.0, -9.0), Vec3::new(20.0, 20.0, 20.0), Vec3::new(0.0, 0.0, 10.0)),
        (Vec3::new(0.5, 0.5, 0.5), Vec3::new(-20.0, 20.0, 0.0), Vec3::new(-1.0, 3.0, 2.0)),
    ];
    let mut outcomes = Vec::new();
    for (p, light, eye) in cases {
        let sv = shading_vectors(p, light, eye);
        let what = t!(
            "lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-1",
            p = format!("{:?}", p),
            light = format!("{:?}", light),
            eye = format!("{:?}", eye)
        );
        let len_hint = if (sv.h.length() - (sv.l + sv.v).length()).abs() < 1e-4 {
            t!("lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-2")
        } else if (sv.h.length() - (sv.l + sv.v).length() / 2.0).abs() < 1e-4 {
            t!("lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-3")
        } else {
            t!("lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-4")
        };
        outcomes.push(Outcome::close(
            t!("lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-5", what = what),
            sv.h.length() as f64,
            1.0,
            1e-5,
            len_hint,
        ));
        let (al, av) = (sv.h.angle_between(sv.l), sv.h.angle_between(sv.v));
        outcomes.push(Outcome::close(
            t!("lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-6", what = what),
            (al - av).to_degrees() as f64,
            0.0,
            1e-2,
            t!("lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-7"),
        ));
        outcomes.push(Outcome::close(
            t!("lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-8", what = what),
            sv.h.dot(sv.l.cross(sv.v)) as f64,
            0.0,
            1e-5,
            t!("lesson4-checks-half-vector-is-unit-and-halfway-between-l-and-v-9"),
        ));
    }
    Outcome::all(outcomes)
}

/// The course's sum adds La inside the light loop: n lights give n·ka·Ia where no light reaches.
pub fn the_course_adds_the_ambient_once_per_light() -> Outcome {
    let m = worked_material(10.0);
    let ia = Vec3::splat(2.0);
    let behind = |x: f32| Light { position: Vec3::new(x, 0.0, -5.0), intensity: Vec3::splat(50.0) };
    let eye = Vec3::new(0.0, 0.0, -10.0);
    let mut outcomes = Vec::new();
    for count in 1..=3 {
        let lights: Vec<Light> = (0..count).map(|k| behind(k as f32)).collect();
        let sum = blinn_phong(&Reference, Vec3::ZERO, Vec3::Z, eye, &lights, ia, &m);
        // Every light is behind the surface, so only the ambient is left: count·0.1·2.
        let expected = count as f64 * 0.2;
        let hint = if (sum.x - 0.2).abs() < 1e-6 && count > 1 {
            t!("lesson4-checks-the-course-adds-the-ambient-once-per-light-1")
        } else if (sum.x as f64) < expected - 1e-6 {
            t!("lesson4-checks-the-course-adds-the-ambient-once-per-light-2")
        } else if (sum.x as f64) > expected + 1e-6 {
            t!("lesson4-checks-the-course-adds-the-ambient-once-per-light-3")
        } else {
            t!("lesson4-checks-the-course-adds-the-ambient-once-per-light-4")
        };
        outcomes.push(Outcome::close(
            t!("lesson4-checks-the-course-adds-the-ambient-once-per-light-5", count = count),
            sum.x as f64,
            expected,
            1e-6,
            hint,
        ));
    }
    Outcome::all(outcomes)
}

/// Renders assets/sphere.obj with the lesson's scene at 96×96 and compares, at the pixels well
/// inside the silhouette, the frame with Blinn-Phong on the exact sphere where the pixel
/// centre's ray meets it (its position and its true normal). The mesh's interpolated normals
/// differ from the true ones by a fraction of a degree, which moves the p = 150 highlight by up
/// to 0.017; shading with the interpolated normal left unnormalized is off by 0.19 there.
pub fn rendered_sphere_matches_the_formulas_on_the_true_sphere() -> Outcome {
    let path = assets_dir().join("sphere.obj");
    let mesh = match crate::assets::load_mesh("sphere.obj") {
        Ok(m) => m,
        Err(e) => {
            return Outcome::check(
                false,
                path.display().to_string(),
                t!("lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-1"),
                e.to_string(),
                t!("lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-2"),
            )
        }
    };
    let scene = Scene::course(mesh, (96, 96));
    let g = scene.render();
    let inverse = scene.matrices.clip_from_view.inverse();
    // The sphere: radius 2.5 (the unit sphere under the course's scale), centred 10 in front of the camera.
    let (centre, radius) = (Vec3::new(0.0, 0.0, -10.0), 2.5);
    let (mut worst, mut worst_at, mut worst_p, mut count) = (0.0f32, (0, 0), 0.0f32, 0);
    for (x, y, s) in g.pixels() {
        let ndc = |z: f32| {
            let q = inverse
                * glam::Vec4::new((x as f32 + 0.5) / 48.0 - 1.0, (y as f32 + 0.5) / 48.0 - 1.0, z, 1.0);
            q.truncate() / q.w
        };
        let dir = ndc(1.0).normalize();
        // |t·dir − c|² = R²: t² − 2t(dir·c) + |c|² − R² = 0, the nearer root.
        let b = dir.dot(centre);
        let disc = b * b - (centre.length_squared() - radius * radius);
        if disc < 0.3 * radius * radius {
            // Too close to the silhouette, where the mesh and the sphere cover different pixels.
            continue;
        }
        let p = dir * (b - disc.sqrt());
        let n = (p - centre) / radius;
        let exact = blinn_phong(
            &Reference,
            p,
            n,
            scene.course.eye,
            &scene.course.lights,
            scene.course.ambient,
            &scene.course.material,
        );
        let shaded = g.framebuffer.get(x, y);
        let err = (shaded - exact).abs().max_element();
        count += 1;
        worst_p = worst_p.max(s.p.distance(p));
        if err > worst {
            (worst, worst_at) = (err, (x, y));
        }
    }
    Outcome::all([
        Outcome::check(
            count > 1000,
            t!("lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-3"),
            t!("lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-4"),
            count.to_string(),
            t!("lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-5"),
        ),
        Outcome::close(
            t!("lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-6"),
            worst_p as f64,
            0.0,
            0.02,
            t!("lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-7"),
        ),
        Outcome::close(
            t!(
                "lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-8",
                worst_at = format!("{:?}", worst_at)
            ),
            worst as f64,
            0.0,
            0.04,
            t!("lesson4-checks-rendered-sphere-matches-the-formulas-on-the-true-sphere-9"),
        ),
    ])
}
