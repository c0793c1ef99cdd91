//! The recorder [`crate::games101::shade`] tells its steps to when tracing: each event becomes
//! a [`Step`] with its values, and the shading vectors become the close-up's arrows.

use glam::{Mat3, Vec3};

use super::{Arrow, Step, Value};
use crate::games101::{Recorder, Scene};
use crate::shading::{shading_vectors, Light, Material, Terms};
use crate::stages::Stage;
use crate::texture::TexelRead;

/// The three reads of (6.2), in the order the shader makes them.
const HEIGHT_READS: [&str; 3] = ["h(u, v)", "h(u + 1/w, v)", "h(u, v + 1/h)"];
const L: [&str; 2] = ["l₁", "l₂"];
const H: [&str; 2] = ["h₁", "h₂"];

/// Keeps what the shader tells it, as steps.
pub(super) struct StepRecorder {
    pub(super) steps: Vec<Step>,
    pub(super) arrows: Vec<Arrow>,
    height_reads: usize,
    lights: usize,
    /// The shading point and normal Blinn-Phong was given.
    point: Option<(Vec3, Vec3)>,
    /// The frame's kh and kn, which the shader does not tell.
    scene: Scene,
}

impl StepRecorder {
    /// A recorder for a frame shaded in `scene`.
    pub(super) fn new(scene: Scene) -> StepRecorder {
        StepRecorder { steps: Vec::new(), arrows: Vec::new(), height_reads: 0, lights: 0, point: None, scene }
    }

    fn arrow(&mut self, label: &'static str, dir: Vec3) {
        self.arrows.push(Arrow { label, dir });
    }
}

impl Recorder for StepRecorder {
    fn normal(&mut self, _interpolated: Vec3, n: Vec3) {
        self.steps.push(Step::new("unit normal", None, None).with("n", n));
        self.arrow("n", n);
    }

    fn texel(&mut self, read: &TexelRead, height: Option<f32>) {
        let lookup = match height {
            Some(_) => HEIGHT_READS.get(self.height_reads).copied().unwrap_or("h"),
            None => "kd = texture(u, v)",
        };
        let mut step = Step::of(Stage::TexelIndex)
            .with("lookup", Value::Text(lookup.into()))
            .with("uv", read.uv)
            .with("texel", Value::Ints(vec![read.index.0 as i64, read.index.1 as i64]))
            .with("rgba", Value::Vector(read.value.to_array().to_vec()));
        if let Some(h) = height {
            self.height_reads += 1;
            step = step.with("h (6.1)", h);
        }
        self.steps.push(step);
    }

    fn bump(&mut self, tbn: Mat3, d_u: f32, d_v: f32, n_bumped: Vec3) {
        let (t, b, n) = (tbn.x_axis, tbn.y_axis, tbn.z_axis);
        self.steps.push(
            Step::new("height differences", Some("6.2"), None)
                .with("kh kn", Value::Vector(vec![self.scene.kh, self.scene.kn]))
                .with("dU dV", Value::Vector(vec![d_u, d_v])),
        );
        self.steps.push(Step::of(Stage::Tbn).with("t", t).with("b", b).with("n", n));
        self.steps.push(
            Step::of(Stage::PerturbedNormal).with("ln", Vec3::new(-d_u, -d_v, 1.0)).with("n′", n_bumped),
        );
        self.arrow("t", t);
        self.arrow("b", b);
        self.arrow("n′", n_bumped);
    }

    fn displaced(&mut self, p: Vec3, n: Vec3, h: f32, p_displaced: Vec3) {
        self.steps.push(
            Step::of(Stage::DisplacedPoint)
                .with("p", p)
                .with("n", n)
                .with("h kn", Value::Vector(vec![h, self.scene.kn]))
                .with("p′", p_displaced),
        );
    }

    fn shading(&mut self, p: Vec3, n: Vec3, m: &Material) {
        self.point = Some((p, n));
        self.steps.push(
            Step::new("shading point", None, None)
                .with("p", p)
                .with("n", n)
                .with("ka", m.ka)
                .with("kd", m.kd)
                .with("ks", m.ks)
                .with("exponent", m.p),
        );
    }

    fn light(&mut self, light: &Light, terms: &Terms) {
        let Some((p, n)) = self.point else { return };
        let k = self.lights;
        self.lights += 1;
        let sv = shading_vectors(p, light.position, self.scene.eye);
        let number = Value::Int(k as i64 + 1);
        self.steps.push(
            Step::new("shading vectors", Some("4.4"), None)
                .with("light", number.clone())
                .with("position", light.position)
                .with("intensity", light.intensity)
                .with("l", sv.l)
                .with("v", sv.v)
                .with("h", sv.h)
                .with("r²", sv.r2),
        );
        self.steps.push(Step::of(Stage::Ambient).with("light", number.clone()).with("La", terms.ambient));
        self.steps.push(
            Step::of(Stage::Diffuse)
                .with("light", number.clone())
                .with("n·l", n.dot(sv.l))
                .with("Ld", terms.diffuse),
        );
        self.steps.push(
            Step::of(Stage::Specular)
                .with("light", number)
                .with("n·h", n.dot(sv.h))
                .with("Ls", terms.specular),
        );
        if k == 0 {
            self.arrow("v", sv.v);
        }
        self.arrow(L.get(k).copied().unwrap_or("l"), sv.l);
        self.arrow(H.get(k).copied().unwrap_or("h"), sv.h);
    }
}
