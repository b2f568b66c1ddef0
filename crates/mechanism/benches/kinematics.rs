//! Criterion benchmarks of the kinematics, single thread:
//! `cargo bench -p hugmb-mechanism --features std,simd` (figures in docs/PERFORMANCE.md).

use criterion::{Criterion, black_box, criterion_main};
use hugmb_mechanism::*;

fn geometry() -> Geometry {
    Geometry::with_home_closure(GeometryParams {
        s: 0.035013,
        d0: 0.054881,
        l1: 0.029112,
        l2: 0.0,
        l3: 0.066866,
        l4: 0.029414,
        ls: 0.2,
        s_min: -0.01,
        s_max: 0.01,
    })
    .unwrap()
}

fn bench(c: &mut Criterion) {
    let g = geometry();
    let bx = driving_range(&g, &DesignLimits::default())
        .unwrap()
        .drive_box();
    let att = Attitude::new(0.17, -0.26);
    let s = 0.003;
    let drive = inverse(&g, att, s).unwrap();
    c.bench_function("ik", |b| {
        b.iter(|| inverse(&g, black_box(att), black_box(s)))
    });
    c.bench_function("inverse_roots (both assemblies, scalar)", |b| {
        b.iter(|| inverse_roots(&g, black_box(att), black_box(s)))
    });
    #[cfg(feature = "simd")]
    c.bench_function("batch::inverse_roots_x4 (4 poses, both assemblies)", |b| {
        let a = [0.17, -0.2, 0.3, 0.05];
        let bb = [-0.26, 0.1, 0.2, -0.4];
        b.iter(|| batch::inverse_roots_x4(&g, black_box(a), black_box(bb), black_box([s; 4])))
    });
    c.bench_function("fk (from the planar estimate)", |b| {
        b.iter(|| forward(&g, black_box(drive), black_box(s)))
    });
    let near = Attitude::new(att.alpha + 1e-3, att.beta - 1e-3);
    let opts = FkOptions::default();
    c.bench_function("fk (tracking, previous solution as guess)", |b| {
        b.iter(|| forward_from(&g, black_box(drive), black_box(s), near, &opts))
    });
    c.bench_function("jacobian (IK + I + I^-1 + condition)", |b| {
        b.iter(|| jacobian(&g, black_box(att), black_box(s)))
    });
    c.bench_function("jacobian_at (known configuration)", |b| {
        b.iter(|| jacobian_at(&g, black_box(att), black_box(s), drive))
    });
    c.bench_function("planar fk (Eqs 3-12, 3-13)", |b| {
        b.iter(|| forward_planar(&g, black_box(drive), black_box(s)))
    });
    let mut group = c.benchmark_group("workspace");
    group.sample_size(10);
    group.bench_function("map 1000 x 1000 poses (exact FK, one thread)", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            map_grid(&g, &bx, 0.0, 1000, 1000, |_, _, _, r| {
                if let Ok(a) = r {
                    acc += a.beta;
                }
            });
            black_box(acc)
        })
    });
    group.finish();
}

// The macro generates an undocumented function.
#[allow(missing_docs)]
mod group {
    criterion::criterion_group!(benches, super::bench);
}
use group::benches;
criterion_main!(benches);
