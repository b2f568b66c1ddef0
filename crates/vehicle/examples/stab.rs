use hugmb_vehicle::*;
use nalgebra::DMatrix;
fn eig(v: &Vehicle, speed: f64) -> Vec<(f64, f64)> {
    let act = Actuators::default();
    let fr = v.frozen(&act).unwrap();
    // find trim thrust: drag at speed
    let x0 = state([0.0; 3], [0.0; 3], [speed, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let mut a2 = act;
    a2.thrust = -v.derivative(&fr, &x0)[7] * 0.0; // placeholder
    let d0 = v.derivative(&fr, &x0);
    // thrust so that u' = 0: u' = Minv (tau..) ; X thrust maps via Minv col 0
    let _ = d0;
    let mut lo = 0.0;
    let mut hi = 10.0;
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        let mut a = act;
        a.thrust = mid;
        let f = v.frozen(&a).unwrap();
        if v.derivative(&f, &x0)[7] > 0.0 {
            hi = mid
        } else {
            lo = mid
        }
    }
    a2.thrust = lo;
    let fr = v.frozen(&a2).unwrap();
    // states: q1,q2,q3 (small-angle: roll, pitch, yaw = 2*q), nu (6)
    let idx = [4usize, 5, 6, 7, 8, 9, 10, 11, 12];
    let n = idx.len();
    let mut j = DMatrix::<f64>::zeros(n, n);
    let h = 1e-6;
    for (c, &k) in idx.iter().enumerate() {
        let mut xp = x0;
        xp[k] += h;
        let mut xm = x0;
        xm[k] -= h;
        let dp = v.derivative(&fr, &xp);
        let dm = v.derivative(&fr, &xm);
        for (r, &kk) in idx.iter().enumerate() {
            j[(r, c)] = (dp[kk] - dm[kk]) / (2.0 * h);
        }
    }
    let e = j.complex_eigenvalues();
    e.iter().map(|z| (z.re, z.im)).collect()
}
fn main() {
    for (wp, fh, sp) in [
        (0.85, 0.18, 0.5),
        (0.85, 0.2, 0.25),
        (0.85, 0.2, 1.0),
        (0.85, 0.2, 1.5),
    ] {
        let mut hull = hugmb_hydro::HullParams::default();
        hull.wing_position = wp;
        hull.fin_height = fh;
        hull.fin_chord = fh;
        hull.fin_position = 1.5 - fh;
        let v = Vehicle::new(hull, 1025.0, VehicleParams::default()).unwrap();
        let mut e = eig(&v, sp);
        e.sort_by(|a, b| b.0.partial_cmp(&a.0).unwrap());
        println!(
            "wing {wp} fin {fh} speed {sp}: {:?}",
            e.iter()
                .take(5)
                .map(|(r, i)| format!("{r:.3}{:+.3}i", i))
                .collect::<Vec<_>>()
        );
    }
}
