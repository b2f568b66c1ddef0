//! The per-pose cost of the studies' kinematics (what the Python package's
//! batches run per pose): `cargo bench -p hugmb-studies --bench pose`.

#![allow(missing_docs)]

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use hugmb_design::Design;
use hugmb_mechanism::{Attitude, inverse_roots};
use hugmb_studies::pose::Poser;

fn poses(c: &mut Criterion) {
    let design = Design::prototype().unwrap();
    let p = Poser::new(&design).unwrap();
    c.bench_function("Poser::ik (both assemblies, safe-box check)", |b| {
        b.iter(|| p.ik(black_box(10.0), black_box(-20.0), Some(black_box(0.0))))
    });
    c.bench_function("inverse_roots (both assemblies)", |b| {
        let att = Attitude::new(10f64.to_radians(), -20f64.to_radians());
        b.iter(|| inverse_roots(&design.geometry, black_box(att), black_box(0.0)))
    });
    // 4096 poses (one Python batch chunk), per batch: divide by 4096.
    let n = 4096;
    let a: Vec<f64> = (0..n).map(|i| 25.0 * ((i as f64 * 1.3).sin())).collect();
    let bb: Vec<f64> = (0..n).map(|i| 25.0 * ((i as f64 * 2.7).sin())).collect();
    let s = vec![0.0; n];
    c.bench_function("Poser::ik_batch, 4096 poses", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            p.ik_batch(black_box(&a), black_box(&bb), black_box(&s), |_, r| {
                if let Ok(r) = r {
                    acc += r.theta1_deg;
                }
                std::ops::ControlFlow::Continue(())
            });
            acc
        })
    });
    c.bench_function("batch::inverse_roots_x4, 4096 poses", |b| {
        let ar: Vec<f64> = a.iter().map(|x| x.to_radians()).collect();
        let br: Vec<f64> = bb.iter().map(|x| x.to_radians()).collect();
        let mut out = vec![None; n];
        b.iter(|| {
            hugmb_mechanism::batch::inverse_roots_slices(
                &design.geometry,
                black_box(&ar),
                black_box(&br),
                black_box(&s),
                &mut out,
            );
            out[n - 1]
        })
    });
    c.bench_function("Poser::fk", |b| {
        b.iter(|| p.fk(black_box(20.0), black_box(-10.0), black_box(0.0)))
    });
    c.bench_function("Poser::jacobian", |b| {
        b.iter(|| p.jacobian(black_box(10.0), black_box(-20.0), black_box(0.0)))
    });
}

criterion_group!(benches, poses);
criterion_main!(benches);
