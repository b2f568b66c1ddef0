use hugmb_vehicle::manoeuvre::*;
use hugmb_vehicle::*;
fn main() {
    let v = Vehicle::new(
        hugmb_hydro::HullParams::default(),
        1025.0,
        VehicleParams::default(),
    )
    .unwrap();
    let what = std::env::args().nth(1).unwrap_or_default();
    let t = std::time::Instant::now();
    match what.as_str() {
        "turn" => {
            for b in [-10.0f64, -15.0, -20.0, -25.0, -30.0] {
                let r = turn(
                    &v,
                    None,
                    &TurnSpec {
                        beta: b.to_radians(),
                        ..Default::default()
                    },
                )
                .unwrap();
                println!("{}", serde_json_like(&format!("{r:?}")));
            }
        }
        "glide" => {
            for a in [0.0f64, 10.0, 20.0, 30.0] {
                let r = glide(
                    &v,
                    None,
                    &GlideSpec {
                        bow_alpha: a.to_radians(),
                        ..Default::default()
                    },
                )
                .unwrap();
                println!(
                    "alpha {a}: steepest {:.2} legs {:?}\n  dive {:?}\n  climb {:?}",
                    r.steepest_pitch_deg, r.legs, r.predicted_dive, r.predicted_climb
                );
            }
        }
        "dbg" => dbg_glide(&v),
        "spiral" => {
            let r = spiral(&v, None, &SpiralSpec::default()).unwrap();
            println!(
                "{:?}",
                SpiralResult {
                    samples: vec![],
                    ..r
                }
            );
        }
        _ => {
            let r = depth_hold(&v, None, &DepthHoldSpec::default()).unwrap();
            for s in r.samples.iter().step_by(60) {
                println!(
                    "{:6.0} d {:7.3} pitch {:6.2} alpha {:6.2} u {:.3} T {:.2}",
                    s.t_s, s.depth_m, s.pitch_deg, s.bow_alpha_deg, s.u_m_s, s.thrust_n
                );
            }
            println!(
                "{:?}",
                DepthHoldResult {
                    samples: vec![],
                    ..r
                }
            );
        }
    }
    println!("{:?}", t.elapsed());
}
fn serde_json_like(s: &str) -> String {
    s.split(", samples").next().unwrap().to_string()
}
#[allow(dead_code)]
pub fn dbg_glide(v: &Vehicle) {
    for a in [0.0f64, 5.0, 10.0, 20.0, 30.0] {
        let spec = GlideSpec {
            bow_alpha: a.to_radians(),
            ..Default::default()
        };
        let act = Actuators {
            bow: BowCommand::new(spec.bow_alpha, 0.0, 0.0),
            buoyancy: -v.params.buoyancy_max,
            movable: v.params.movable_travel,
            thrust: 0.0,
        };
        let r = hugmb_vehicle::steady::steady_glide(v, &act);
        println!("a {a}: {:?}", r);
        // simulate long with fixed settings
        let x0 = state([0.0, 0.0, 5.0], [0.0; 3], [0.05, 0.0, 0.0, 0.0, 0.0, 0.0]);
        let mut sim = Sim::new(v, None, x0, act, 0.02).unwrap();
        let log = sim.run(600.0, 50.0, |_, _, _| act).unwrap();
        for s in log {
            print!(
                "[{:.0}: th {:.1} V {:.3} w {:.3}] ",
                s.t_s, s.pitch_deg, s.speed_m_s, s.w_m_s
            );
        }
        println!();
    }
}
