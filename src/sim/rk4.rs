//! The classical explicit fourth-order Runge-Kutta step (Kutta 1901; Hairer, Norsett & Wanner,
//! *Solving Ordinary Differential Equations I*, 1993, Table II.1.2) for `dx/dt = f(t, x)`.

/// Scratch vectors of one step, kept between steps to avoid allocation, and the first stage
/// `f(t, x)` of the next step when the caller has evaluated it already.
#[derive(Clone, Debug, Default)]
pub(super) struct Rk4 {
    k: [Vec<f64>; 4],
    stage: Vec<f64>,
    known: Option<KnownStage>,
}

/// `f(t, x)` evaluated outside a step, with what it was evaluated at: `t`, `x` and `context`
/// (whatever else `f` depends on, e.g. the held inputs), all compared bit for bit.
#[derive(Clone, Debug)]
struct KnownStage {
    t: u64,
    x: Vec<u64>,
    context: Vec<u64>,
    dx: Vec<f64>,
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|v| v.to_bits()).collect()
}

impl KnownStage {
    fn matches(&self, t: f64, x: &[f64], context: &[f64]) -> bool {
        let same = |a: &[u64], b: &[f64]| a.len() == b.len() && a.iter().zip(b).all(|(a, b)| *a == b.to_bits());
        self.t == t.to_bits() && same(&self.x, x) && same(&self.context, context)
    }
}

impl Rk4 {
    /// Keeps `dx = f(t, x)` (evaluated with `context`) for the next step that starts from
    /// exactly this `t`, `x` and `context`: that step then skips its first evaluation and
    /// gives the same bits as if it had made it.
    pub(super) fn remember_first_stage(&mut self, t: f64, x: &[f64], context: &[f64], dx: &[f64]) {
        self.known = Some(KnownStage { t: t.to_bits(), x: bits(x), context: bits(context), dx: dx.to_vec() });
    }

    /// Advances `x` from `t` by `h`; `f(t, x, dx)` writes the derivative or fails. The first
    /// stage is the remembered one if it was evaluated at this `t`, `x` and `context`.
    pub(super) fn step<E>(&mut self, t: f64, h: f64, x: &mut [f64], context: &[f64], mut f: impl FnMut(f64, &[f64], &mut [f64]) -> Result<(), E>) -> Result<(), E> {
        let n = x.len();
        for k in self.k.iter_mut() {
            k.resize(n, 0.0);
        }
        self.stage.resize(n, 0.0);
        let [k1, k2, k3, k4] = &mut self.k;
        match self.known.take() {
            Some(known) if known.matches(t, x, context) => k1.copy_from_slice(&known.dx),
            _ => f(t, x, k1)?,
        }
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
