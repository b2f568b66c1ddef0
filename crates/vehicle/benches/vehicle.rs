//! Criterion benchmarks of the vehicle: one derivative, one RK4 step, and
//! the target, a 1200 s depth hold at dt = 0.02 s (60 000 steps)
//! with the mechanism's reach checked on every bow command.

use criterion::{Criterion, criterion_main};
use hugmb_hydro::HullParams;
use hugmb_mechanism::{DesignLimits, Geometry, GeometryParams, driving_range};
use hugmb_vehicle::integrate::rk4_step;
use hugmb_vehicle::manoeuvre::{DepthHoldSpec, depth_hold};
use hugmb_vehicle::*;
use std::hint::black_box;

fn envelope() -> BowEnvelope {
    // designs/prototype.toml (the reconstructed prototype).
    let g = Geometry::with_home_closure(GeometryParams {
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
    .unwrap();
    let limits = DesignLimits::new(50f64.to_radians(), 40f64.to_radians()).unwrap();
    BowEnvelope {
        geometry: g,
        drive_box: driving_range(&g, &limits).unwrap().drive_box(),
    }
}

fn bench(c: &mut Criterion) {
    let v = Vehicle::new(HullParams::default(), 1025.0, VehicleParams::default()).unwrap();
    let act = Actuators {
        bow: BowCommand::new(0.05, -0.2, 0.0),
        thrust: 1.0,
        ..Actuators::default()
    };
    let fr = v.frozen(&act).unwrap();
    let x = state(
        [0.0; 3],
        [0.05, 0.1, 0.3],
        [0.5, 0.02, 0.01, 0.01, 0.02, 0.05],
    );
    c.bench_function("vehicle derivative", |b| {
        b.iter(|| v.derivative(black_box(&fr), black_box(&x)))
    });
    c.bench_function("vehicle rk4 step", |b| {
        b.iter(|| rk4_step(&v, black_box(&fr), black_box(&x), 0.02))
    });
    c.bench_function("vehicle frozen (mass matrix inverse)", |b| {
        b.iter(|| v.frozen(black_box(&act)))
    });
    let env = envelope();
    let mut g = c.benchmark_group("depth hold");
    g.sample_size(20);
    g.bench_function("1200 s at dt 0.02 s, reach checked", |b| {
        b.iter(|| {
            depth_hold(
                &v,
                Some(&env),
                &DepthHoldSpec {
                    log_every: 1.0,
                    ..DepthHoldSpec::default()
                },
            )
            .unwrap()
            .max_depth_error_m
        })
    });
    g.finish();
}

// The macro generates an undocumented function.
#[allow(missing_docs)]
mod group {
    criterion::criterion_group!(benches, super::bench);
}
use group::benches;
criterion_main!(benches);
