//! The mistakes lesson 1's exercise hints recognise in a viewport or projection matrix. Each is
//! recognised by the matrix it produces for the check's own numbers: the whole matrix for a
//! transposed one, else the one row it changes (the bottom row is w, the first two x and y, the
//! third z), so a hint names a mistake only when the learner's matrix has exactly that row.

use crate::t;
use glam::{Mat4, Vec3, Vec4};

use crate::practice::suspect;
use crate::stages::{Reference, Stages};
use crate::transform::{orthographic, persp_to_ortho, scale, translate, Frustum};

/// Said when the image comes out upside down: a message id of the catalogue.
pub const UPSIDE_DOWN: &str = "lesson1-mistake-upside-down";

/// Whether two rows agree to a relative 1e-4 (and are finite).
fn same_row(a: &Vec4, b: &Vec4) -> bool {
    a.is_finite() && (*a - *b).abs().cmple(1e-4 * (Vec4::ONE + b.abs())).all()
}

/// Whether two matrices agree row by row.
fn same_matrix(a: &Mat4, b: &Mat4) -> bool {
    (0..4).all(|i| same_row(&a.row(i), &b.row(i)))
}

/// Whether two pairs of rows agree.
fn same_rows(a: &(Vec4, Vec4), b: &(Vec4, Vec4)) -> bool {
    same_row(&a.0, &b.0) && same_row(&a.1, &b.1)
}

fn row(v: Vec4) -> String {
    format!("({:.4}, {:.4}, {:.4}, {:.4})", v.x, v.y, v.z, v.w)
}

/// The x and y rows of a matrix that scales x by `sx` and y by `sy` and moves them by `tx`, `ty`.
fn xy(sx: f32, tx: f32, sy: f32, ty: f32) -> (Vec4, Vec4) {
    (Vec4::new(sx, 0.0, 0.0, tx), Vec4::new(0.0, sy, 0.0, ty))
}

/// What is wrong with the viewport matrix `m` of a `w`×`h` image.
pub fn viewport_hint(m: &Mat4, w: u32, h: u32) -> String {
    let good = Reference.viewport(w, h);
    if same_matrix(m, &good) {
        return String::new();
    }
    if same_matrix(m, &good.transpose()) {
        return t!("lesson1-mistake-viewport-hint-1");
    }
    if !same_row(&m.row(3), &Vec4::W) {
        return t!("lesson1-mistake-viewport-hint-2", v1 = row(m.row(3)));
    }
    let (wf, hf) = (w as f32, h as f32);
    let rows = (m.row(0), m.row(1));
    let expected = (good.row(0), good.row(1));
    if !same_rows(&rows, &expected) {
        let suspects = [
            (xy(wf / 2.0, wf / 2.0, -hf / 2.0, hf / 2.0), UPSIDE_DOWN),
            (xy(wf / 2.0, 0.0, hf / 2.0, 0.0), "lesson1-mistake-viewport-hint-3"),
            (xy(hf / 2.0, hf / 2.0, wf / 2.0, wf / 2.0), "lesson1-mistake-viewport-hint-4"),
            (
                xy((wf - 1.0) / 2.0, (wf - 1.0) / 2.0, (hf - 1.0) / 2.0, (hf - 1.0) / 2.0),
                "lesson1-mistake-viewport-hint-5",
            ),
            (xy(wf, wf, hf, hf), "lesson1-mistake-viewport-hint-6"),
        ];
        return suspect(&rows, &expected, &suspects, same_rows).map(|id| t!(id)).unwrap_or_else(|| {
            t!(
                "lesson1-mistake-viewport-hint-7",
                v1 = row(expected.0),
                v2 = row(expected.1),
                v3 = row(rows.0),
                v4 = row(rows.1)
            )
        });
    }
    let z = m.row(2);
    let course = Vec4::new(0.0, 0.0, (50.0 - 0.1) / 2.0, (50.0 + 0.1) / 2.0);
    let why = if same_row(&z, &course) {
        t!("lesson1-mistake-viewport-hint-8")
    } else if same_row(&z, &Vec4::new(0.0, 0.0, 0.5, 0.5)) {
        t!("lesson1-mistake-viewport-hint-9")
    } else {
        t!("lesson1-mistake-viewport-hint-10")
    };
    t!("lesson1-mistake-viewport-hint-11", why = why, v2 = row(z))
}

/// The reference's projection and its two factors, `ortho` and the squish `persp→ortho`.
struct Factors {
    p: Mat4,
    ortho: Mat4,
    squish: Mat4,
    f: Frustum,
}

impl Factors {
    fn new(fov: f32, aspect: f32, near: f32, far: f32) -> Factors {
        let f = Frustum::from_fov(fov, aspect, near, far);
        Factors {
            p: Reference.perspective(fov, aspect, near, far),
            ortho: orthographic(&f),
            squish: persp_to_ortho(near, far),
            f,
        }
    }

    /// The squish with its z row (0, 0, a·(n + f), b·n·f).
    fn squish_z(&self, a: f32, b: f32) -> Mat4 {
        let (n, f) = (self.f.near, self.f.far);
        let mut s = self.squish;
        s.z_axis.z = a * (n + f);
        s.w_axis.z = b * n * f;
        s
    }
}

/// What is wrong with the projection `m` of (`fov`, `aspect`, `near`, `far`).
pub fn perspective_hint(m: &Mat4, fov: f32, aspect: f32, near: f32, far: f32) -> String {
    let r = Factors::new(fov, aspect, near, far);
    if same_matrix(m, &r.p) {
        return String::new();
    }
    const TRANSPOSED: &str = "lesson1-mistake-perspective-hint-1";
    let whole = [
        (r.p.transpose(), TRANSPOSED),
        (r.ortho.transpose() * r.squish.transpose(), TRANSPOSED),
        (r.squish * r.ortho, "lesson1-mistake-perspective-hint-2"),
    ];
    if let Some(hint) = suspect(m, &r.p, &whole, same_matrix) {
        return t!(hint);
    }
    let w_row = m.row(3);
    if !same_row(&w_row, &r.p.row(3)) {
        let suspects = [
            (Vec4::W, "lesson1-mistake-perspective-hint-3"),
            (Vec4::Z, "lesson1-mistake-perspective-hint-4"),
        ];
        return suspect(&w_row, &r.p.row(3), &suspects, same_row)
            .map(|id| t!(id))
            .unwrap_or_else(|| t!("lesson1-mistake-perspective-hint-5", v1 = row(w_row)));
    }
    let rows = (m.row(0), m.row(1));
    let expected = (r.p.row(0), r.p.row(1));
    if !same_rows(&rows, &expected) {
        // cot(fov/2) is the y scale; the x scale divides it by the aspect.
        let cot = |half_angle: f32| 1.0 / half_angle.tan();
        let c = cot(fov.to_radians() / 2.0);
        let d = |sx: f32, sy: f32| xy(sx, 0.0, sy, 0.0);
        let suspects = [
            (d(cot(fov / 2.0) / aspect, cot(fov / 2.0)), "lesson1-mistake-perspective-hint-6"),
            (d(cot(fov.to_radians()) / aspect, cot(fov.to_radians())), "lesson1-mistake-perspective-hint-7"),
            (d(c * aspect, c), "lesson1-mistake-perspective-hint-8"),
            (d(c, c), "lesson1-mistake-perspective-hint-9"),
            (d(c, c * aspect), "lesson1-mistake-perspective-hint-10"),
            (d(c / aspect / 2.0, c / 2.0), "lesson1-mistake-perspective-hint-11"),
            (d(c / aspect, -c), "lesson1-mistake-perspective-hint-12"),
            (d(-c / aspect, -c), "lesson1-mistake-perspective-hint-13"),
            (d(-c / aspect, c), "lesson1-mistake-perspective-hint-14"),
        ];
        return suspect(&rows, &expected, &suspects, same_rows).map(|id| t!(id)).unwrap_or_else(|| {
            t!(
                "lesson1-mistake-perspective-hint-15",
                v1 = row(expected.0),
                v2 = row(expected.1),
                v3 = row(rows.0),
                v4 = row(rows.1)
            )
        });
    }
    let z_row = m.row(2);
    let (s, centre) = ortho_parts(&r.f);
    let suspects = [
        (-r.p.row(2), "lesson1-mistake-perspective-hint-16"),
        ((r.ortho * r.squish_z(-1.0, -1.0)).row(2), "lesson1-mistake-perspective-hint-17"),
        ((r.ortho * r.squish_z(1.0, -1.0)).row(2), "lesson1-mistake-perspective-hint-18"),
        ((scale(s) * r.squish).row(2), "lesson1-mistake-perspective-hint-19"),
        ((translate(-centre) * scale(s) * r.squish).row(2), "lesson1-mistake-perspective-hint-20"),
    ];
    let ndc_z = |d: f32| {
        let c = *m * Vec4::new(0.0, 0.0, -d, 1.0);
        c.z / c.w
    };
    suspect(&z_row, &r.p.row(2), &suspects, same_row).map(|id| t!(id)).unwrap_or_else(|| {
        t!(
            "lesson1-mistake-perspective-hint-21",
            v1 = format!("{:.4}", ndc_z(near)),
            v2 = format!("{:.4}", ndc_z(far)),
            v3 = row(r.p.row(2)),
            v4 = row(z_row)
        )
    })
}

/// The scale of the orthographic part and the box's centre: `M_ortho = scale(s) · translate(−centre)`.
fn ortho_parts(f: &Frustum) -> (Vec3, Vec3) {
    let centre = Vec3::new(0.0, 0.0, -(f.near + f.far) / 2.0);
    let s = Vec3::new(2.0 / (f.r - f.l), 2.0 / (f.t - f.b), -2.0 / (f.far - f.near));
    (s, centre)
}
