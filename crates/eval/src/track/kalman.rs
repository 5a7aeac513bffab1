//! The constant-velocity Kalman filters of ByteTrack (state x, y, a = w/h, h) and BoT-SORT
//! (state x, y, w, h), with the official noise terms: std weights 1/20 (position) and 1/160
//! (velocity), scaled by the box height (ByteTrack) or width and height (BoT-SORT).

pub type Vec8 = [f64; 8];
pub type Mat8 = [[f64; 8]; 8];
type Mat4 = [[f64; 4]; 4];

const WP: f64 = 1.0 / 20.0;
const WV: f64 = 1.0 / 160.0;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// (cx, cy, w/h, h): ByteTrack.
    Xyah,
    /// (cx, cy, w, h): BoT-SORT.
    Xywh,
}

fn diag_sq(std: &[f64; 8]) -> Mat8 {
    let mut m = [[0.0; 8]; 8];
    for i in 0..8 {
        m[i][i] = std[i] * std[i];
    }
    m
}

impl Layout {
    /// Measurement from a `left, top, width, height` box.
    pub fn measure(self, tlwh: [f64; 4]) -> [f64; 4] {
        let [x, y, w, h] = tlwh;
        let (cx, cy) = (x + w / 2.0, y + h / 2.0);
        match self {
            Layout::Xyah => [cx, cy, w / h, h],
            Layout::Xywh => [cx, cy, w, h],
        }
    }

    /// `left, top, width, height` from a state mean.
    pub fn tlwh(self, mean: &Vec8) -> [f64; 4] {
        let w = match self {
            Layout::Xyah => mean[2] * mean[3],
            Layout::Xywh => mean[2],
        };
        let h = mean[3];
        [mean[0] - w / 2.0, mean[1] - h / 2.0, w, h]
    }

    pub fn initiate(self, z: [f64; 4]) -> (Vec8, Mat8) {
        let mean = [z[0], z[1], z[2], z[3], 0.0, 0.0, 0.0, 0.0];
        let std = match self {
            Layout::Xyah => {
                let h = z[3];
                [2.0 * WP * h, 2.0 * WP * h, 1e-2, 2.0 * WP * h, 10.0 * WV * h, 10.0 * WV * h, 1e-5, 10.0 * WV * h]
            }
            Layout::Xywh => {
                let (w, h) = (z[2], z[3]);
                [2.0 * WP * w, 2.0 * WP * h, 2.0 * WP * w, 2.0 * WP * h, 10.0 * WV * w, 10.0 * WV * h, 10.0 * WV * w, 10.0 * WV * h]
            }
        };
        (mean, diag_sq(&std))
    }

    fn process_noise(self, mean: &Vec8) -> Mat8 {
        let std = match self {
            Layout::Xyah => {
                let h = mean[3];
                [WP * h, WP * h, 1e-2, WP * h, WV * h, WV * h, 1e-5, WV * h]
            }
            Layout::Xywh => {
                let (w, h) = (mean[2], mean[3]);
                [WP * w, WP * h, WP * w, WP * h, WV * w, WV * h, WV * w, WV * h]
            }
        };
        diag_sq(&std)
    }

    fn measurement_noise(self, mean: &Vec8) -> Mat4 {
        let std = match self {
            Layout::Xyah => {
                let h = mean[3];
                [WP * h, WP * h, 1e-1, WP * h]
            }
            Layout::Xywh => [WP * mean[2], WP * mean[3], WP * mean[2], WP * mean[3]],
        };
        let mut r = [[0.0; 4]; 4];
        for i in 0..4 {
            r[i][i] = std[i] * std[i];
        }
        r
    }

    /// One step of the motion model: x += v, P = F P Fᵀ + Q.
    pub fn predict(self, mean: &mut Vec8, cov: &mut Mat8) {
        let q = self.process_noise(mean);
        for i in 0..4 {
            mean[i] += mean[i + 4];
        }
        // F = [[I, I], [0, I]] on the 4x4 blocks [[A, B], [C, D]] of P:
        // F P Fᵀ = [[A + B + C + D, B + D], [C + D, D]].
        let p = *cov;
        let mut out = [[0.0; 8]; 8];
        for i in 0..4 {
            for j in 0..4 {
                let (a, b, c, d) = (p[i][j], p[i][j + 4], p[i + 4][j], p[i + 4][j + 4]);
                out[i][j] = a + b + c + d;
                out[i][j + 4] = b + d;
                out[i + 4][j] = c + d;
                out[i + 4][j + 4] = d;
            }
        }
        for i in 0..8 {
            for j in 0..8 {
                out[i][j] += q[i][j];
            }
        }
        *cov = out;
    }

    /// Correct the state with measurement `z` (same layout as the state's first four entries).
    pub fn update(self, mean: &mut Vec8, cov: &mut Mat8, z: [f64; 4]) {
        let r = self.measurement_noise(mean);
        // S = H P Hᵀ + R; PHt = P Hᵀ (8x4).
        let mut s = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                s[i][j] = cov[i][j] + r[i][j];
            }
        }
        let l = cholesky(&s);
        // K = P Hᵀ S⁻¹, row by row: K[i] solves S k = (P Hᵀ)[i] since S is symmetric.
        let mut k = [[0.0; 4]; 8];
        for i in 0..8 {
            let row = [cov[i][0], cov[i][1], cov[i][2], cov[i][3]];
            k[i] = cho_solve(&l, row);
        }
        let innov = [z[0] - mean[0], z[1] - mean[1], z[2] - mean[2], z[3] - mean[3]];
        for i in 0..8 {
            mean[i] += (0..4).map(|j| k[i][j] * innov[j]).sum::<f64>();
        }
        // P - K S Kᵀ
        let mut ks = [[0.0; 4]; 8];
        for i in 0..8 {
            for j in 0..4 {
                ks[i][j] = (0..4).map(|m| k[i][m] * s[m][j]).sum();
            }
        }
        for i in 0..8 {
            for j in 0..8 {
                cov[i][j] -= (0..4).map(|m| ks[i][m] * k[j][m]).sum::<f64>();
            }
        }
    }
}

fn cholesky(s: &Mat4) -> Mat4 {
    let mut l = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..=i {
            let sum: f64 = (0..j).map(|k| l[i][k] * l[j][k]).sum();
            if i == j {
                l[i][j] = (s[i][i] - sum).max(f64::MIN_POSITIVE).sqrt();
            } else {
                l[i][j] = (s[i][j] - sum) / l[j][j];
            }
        }
    }
    l
}

fn cho_solve(l: &Mat4, b: [f64; 4]) -> [f64; 4] {
    let mut y = [0.0; 4];
    for i in 0..4 {
        y[i] = (b[i] - (0..i).map(|k| l[i][k] * y[k]).sum::<f64>()) / l[i][i];
    }
    let mut x = [0.0; 4];
    for i in (0..4).rev() {
        x[i] = (y[i] - (i + 1..4).map(|k| l[k][i] * x[k]).sum::<f64>()) / l[i][i];
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn update_moves_towards_the_measurement_and_shrinks_the_covariance() {
        for layout in [Layout::Xyah, Layout::Xywh] {
            let z0 = layout.measure([100.0, 50.0, 40.0, 80.0]);
            let (mut m, mut p) = layout.initiate(z0);
            layout.predict(&mut m, &mut p);
            let before = p[0][0];
            let z1 = layout.measure([110.0, 50.0, 40.0, 80.0]);
            layout.update(&mut m, &mut p, z1);
            assert!(m[0] > z0[0] && m[0] < z1[0], "{layout:?}: {}", m[0]);
            assert!(p[0][0] < before);
            let back = layout.tlwh(&m);
            assert!((back[3] - 80.0).abs() < 1e-9);
        }
    }

    #[test]
    fn constant_velocity_is_learned() {
        let layout = Layout::Xyah;
        let (mut m, mut p) = layout.initiate(layout.measure([0.0, 0.0, 10.0, 20.0]));
        for f in 1..60 {
            layout.predict(&mut m, &mut p);
            layout.update(&mut m, &mut p, layout.measure([3.0 * f as f64, 0.0, 10.0, 20.0]));
        }
        assert!((m[4] - 3.0).abs() < 0.05, "vx = {}", m[4]);
    }

    #[test]
    fn cholesky_solves_spd_systems() {
        let s = [[4.0, 1.0, 0.0, 0.0], [1.0, 3.0, 0.5, 0.0], [0.0, 0.5, 2.0, 0.1], [0.0, 0.0, 0.1, 1.0]];
        let x = cho_solve(&cholesky(&s), [1.0, 2.0, 3.0, 4.0]);
        for i in 0..4 {
            let b: f64 = (0..4).map(|j| s[i][j] * x[j]).sum();
            assert!((b - [1.0, 2.0, 3.0, 4.0][i]).abs() < 1e-12);
        }
    }
}
