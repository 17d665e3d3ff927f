//! C81 airfoil tables: lift, drag and quarter-chord moment coefficients tabulated against angle of
//! attack (degrees in the file) and Mach number, read from the fixed-column C81 format and
//! interpolated bilinearly.
//!
//! Layout (as used by CAMRAD, UMARC and most comprehensive codes): line 1 holds the airfoil name
//! in columns 1-30 and six two-column integers in columns 31-42: the numbers of Mach numbers and
//! of angles of attack of the lift, the drag and the moment tables. Each table follows: its Mach
//! numbers in seven-column fields starting at column 8 (nine a line, continued on further lines
//! with columns 1-7 blank), then one row per angle of attack: the angle in columns 1-7 and the
//! coefficients at each Mach number in seven-column fields (nine a line, continued likewise).

use super::AeroError;
use super::airfoil::Coefficients;

const FIELD: usize = 7;
const PER_LINE: usize = 9;

/// One coefficient tabulated against angle of attack (rad, ascending) and Mach (ascending).
#[derive(Clone, Debug, PartialEq)]
pub struct CoefficientTable {
    /// Mach numbers, ascending.
    pub mach: Vec<f64>,
    /// Angles of attack (rad), ascending.
    pub alpha: Vec<f64>,
    /// Values, row-major: `values[i * mach.len() + j]` at `alpha[i]`, `mach[j]`.
    pub values: Vec<f64>,
}

impl CoefficientTable {
    /// Bilinear interpolation; outside the tabulated range the nearest edge value is used
    /// (clamped, not extrapolated). A NaN angle or Mach number gives NaN.
    pub fn interpolate(&self, alpha: f64, mach: f64) -> f64 {
        let (i, fa) = bracket(&self.alpha, alpha);
        let (j, fm) = bracket(&self.mach, mach);
        let n = self.mach.len();
        let at = |r: usize, c: usize| self.values[r * n + c];
        let (i1, j1) = ((i + 1).min(self.alpha.len() - 1), (j + 1).min(n - 1));
        let lo = at(i, j) + fm * (at(i, j1) - at(i, j));
        let hi = at(i1, j) + fm * (at(i1, j1) - at(i1, j));
        lo + fa * (hi - lo)
    }
}

/// Index `i` and fraction `f` with `x` between `grid[i]` and `grid[i + 1]`, clamped to the grid;
/// a NaN fraction for a NaN `x`.
fn bracket(grid: &[f64], x: f64) -> (usize, f64) {
    if x.is_nan() {
        return (0, f64::NAN);
    }
    let last = grid.len() - 1;
    if last == 0 || x <= grid[0] {
        return (0, 0.0);
    }
    if x >= grid[last] {
        return (last, 0.0);
    }
    let i = grid.partition_point(|&g| g <= x) - 1;
    (i, (x - grid[i]) / (grid[i + 1] - grid[i]))
}

/// A C81 airfoil: lift, drag and moment tables.
#[derive(Clone, Debug, PartialEq)]
pub struct C81Table {
    /// Airfoil name from columns 1-30 of the header.
    pub name: String,
    /// Lift coefficient table.
    pub lift: CoefficientTable,
    /// Drag coefficient table.
    pub drag: CoefficientTable,
    /// Quarter-chord moment coefficient table (nose up +).
    pub moment: CoefficientTable,
}

impl C81Table {
    /// Coefficients at `alpha` (rad, `(-pi, pi]`) and Mach number `mach` by bilinear interpolation.
    pub fn coefficients(&self, alpha: f64, mach: f64) -> Coefficients {
        Coefficients { cl: self.lift.interpolate(alpha, mach), cd: self.drag.interpolate(alpha, mach), cm: self.moment.interpolate(alpha, mach) }
    }

    /// The angles of attack and Mach numbers all three tables cover.
    pub fn range(&self) -> super::airfoil::TableRange {
        let tables = [&self.lift, &self.drag, &self.moment];
        let span =
            |grid: fn(&CoefficientTable) -> &[f64]| tables.iter().map(|t| grid(t)).fold((f64::NEG_INFINITY, f64::INFINITY), |(lo, hi), g| (lo.max(g[0]), hi.min(g[g.len() - 1])));
        super::airfoil::TableRange { alpha: span(|t| &t.alpha), mach: span(|t| &t.mach) }
    }

    /// Parses C81 text; `source_name` labels the errors (e.g. the file name). A malformed table
    /// is an [`AeroError::C81`] naming the line.
    pub fn parse(text: &str, source_name: &str) -> Result<Self, AeroError> {
        let mut reader = Reader { lines: text.lines().collect(), next: 0, source_name };
        let (name, counts) = reader.header()?;
        let lift = reader.table(counts[0], counts[1])?;
        let drag = reader.table(counts[2], counts[3])?;
        let moment = reader.table(counts[4], counts[5])?;
        Ok(Self { name, lift, drag, moment })
    }
}

struct Reader<'a> {
    lines: Vec<&'a str>,
    next: usize,
    source_name: &'a str,
}

impl<'a> Reader<'a> {
    fn error(&self, line: usize, message: String) -> AeroError {
        AeroError::C81 { source_name: self.source_name.to_string(), line, message }
    }

    /// The next line and its 1-based number.
    fn line(&mut self) -> Result<(&'a str, usize), AeroError> {
        let number = self.next + 1;
        let line = *self.lines.get(self.next).ok_or_else(|| self.error(number, "unexpected end of table".to_string()))?;
        self.next += 1;
        Ok((line, number))
    }

    fn header(&mut self) -> Result<(String, [usize; 6]), AeroError> {
        let (line, number) = self.line()?;
        let chars: Vec<char> = line.chars().collect();
        let name: String = chars.iter().take(30).collect();
        let mut counts = [0usize; 6];
        for (k, count) in counts.iter_mut().enumerate() {
            let start = 30 + 2 * k;
            let field: String = chars.iter().skip(start).take(2).collect();
            *count = field
                .trim()
                .parse()
                .ok()
                .filter(|&n| n > 0)
                .ok_or_else(|| self.error(number, format!("columns {}-{}: expected a positive count, found `{field}`", start + 1, start + 2)))?;
        }
        Ok((name.trim().to_string(), counts))
    }

    /// `count` numbers in seven-column fields from column 8, nine a line.
    fn continued_fields(&mut self, count: usize, first_line_lead: Option<(&'a str, usize)>) -> Result<Vec<f64>, AeroError> {
        let mut values = Vec::with_capacity(count);
        let mut pending = first_line_lead;
        while values.len() < count {
            let (line, number) = match pending.take() {
                Some(lead) => lead,
                None => self.line()?,
            };
            let wanted = (count - values.len()).min(PER_LINE);
            for k in 0..wanted {
                values.push(self.field(line, number, 1 + k)?);
            }
        }
        Ok(values)
    }

    /// The `k`-th seven-column field of a line (0 = columns 1-7).
    fn field(&self, line: &str, number: usize, k: usize) -> Result<f64, AeroError> {
        let text: String = line.chars().skip(k * FIELD).take(FIELD).collect();
        text.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| self.error(number, format!("columns {}-{}: expected a number, found `{}`", k * FIELD + 1, (k + 1) * FIELD, text.trim())))
    }

    fn table(&mut self, n_mach: usize, n_alpha: usize) -> Result<CoefficientTable, AeroError> {
        let mach_line = self.next + 1;
        let mach = self.continued_fields(n_mach, None)?;
        if let Some(k) = mach.windows(2).position(|w| w[1] <= w[0]) {
            return Err(self.error(mach_line, format!("Mach numbers must increase strictly (entry {} after {})", k + 2, k + 1)));
        }
        let mut alpha: Vec<f64> = Vec::with_capacity(n_alpha);
        let mut values = Vec::with_capacity(n_alpha * n_mach);
        for _ in 0..n_alpha {
            let (line, number) = self.line()?;
            let a = self.field(line, number, 0)?.to_radians();
            if alpha.last().is_some_and(|&prev| a <= prev) {
                return Err(self.error(number, "angles of attack must increase strictly".to_string()));
            }
            alpha.push(a);
            values.extend(self.continued_fields(n_mach, Some((line, number)))?);
        }
        Ok(CoefficientTable { mach, alpha, values })
    }
}
