//! The classical explicit fourth-order Runge-Kutta step (Kutta 1901; Hairer, Norsett & Wanner,
//! *Solving Ordinary Differential Equations I*, 1993, Table II.1.2) for `dx/dt = f(t, x)`.

/// Scratch vectors of one step, kept between steps to avoid allocation.
#[derive(Clone, Debug, Default)]
pub(super) struct Rk4 {
    k: [Vec<f64>; 4],
    stage: Vec<f64>,
}

impl Rk4 {
    /// Advances `x` from `t` by `h`; `f(t, x, dx)` writes the derivative or fails.
    pub(super) fn step<E>(&mut self, t: f64, h: f64, x: &mut [f64], mut f: impl FnMut(f64, &[f64], &mut [f64]) -> Result<(), E>) -> Result<(), E> {
        let n = x.len();
        for k in self.k.iter_mut() {
            k.resize(n, 0.0);
        }
        self.stage.resize(n, 0.0);
        let [k1, k2, k3, k4] = &mut self.k;
        f(t, x, k1)?;
        stage(&mut self.stage, x, k1, 0.5 * h);
        f(t + 0.5 * h, &self.stage, k2)?;
        stage(&mut self.stage, x, k2, 0.5 * h);
        f(t + 0.5 * h, &self.stage, k3)?;
        stage(&mut self.stage, x, k3, h);
        f(t + h, &self.stage, k4)?;
        for i in 0..n {
            x[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        }
        Ok(())
    }
}

/// `out = x + a k`.
fn stage(out: &mut [f64], x: &[f64], k: &[f64], a: f64) {
    for i in 0..x.len() {
        out[i] = x[i] + a * k[i];
    }
}
