//! The native figure beside the browser's: the page's own frame (`App::render`, phong at
//! 512×512, perspective-correct, the tutor's sphere), timed the way `web/bench.mjs` times the
//! WebAssembly build. `cargo run --release -p tutor-web --example bench [SHADER] [FRAMES]`.

use std::time::Instant;

use tutor::games101::Shader;
use tutor::Interpolation;
use tutor_web::app::App;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let name = args.get(1).map_or("phong", String::as_str);
    let frames: usize = args.get(2).and_then(|n| n.parse().ok()).unwrap_or(60);
    let shader = Shader::ALL.into_iter().find(|s| s.name() == name).expect("a shader name");
    let mut app = App::new().expect("the embedded assets load");
    let mut ms = Vec::new();
    let mut cpu_start = None;
    for k in 0..frames + 10 {
        if k == 10 {
            cpu_start = cpu_ns();
        }
        let frame = app.frame((512, 512), 140.0 + k as f32, Interpolation::PerspectiveCorrect);
        let started = Instant::now();
        app.render(shader, frame).expect("the frame renders");
        if k >= 10 {
            ms.push(started.elapsed().as_secs_f64() * 1e3);
        }
    }
    let cpu = cpu_start.zip(cpu_ns()).map(|(a, b)| (b - a) as f64 / 1e6 / frames as f64);
    ms.sort_by(f64::total_cmp);
    println!(
        "native {name} 512x512: median {:.1} ms, min {:.1} ms over {frames} frames{}",
        ms[ms.len() / 2],
        ms[0],
        cpu.map_or(String::new(), |c| format!("; CPU time {c:.1} ms per frame"))
    );
}

/// The CPU time this thread has run, in ns (Linux's /proc/thread-self/schedstat), which the
/// machine's other load does not inflate the way it does the wall clock.
fn cpu_ns() -> Option<u64> {
    let stat = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    stat.split_whitespace().next()?.parse().ok()
}
