//! The spanwise station grid: x/R = k/10, k = 0..10, from the blade root. The distributed
//! external loads are given on it (`station[k].load_*`, linearly interpolated between stations,
//! theory/aerodynamics.md §4) and the spanwise outputs are read on it (`station[k].*`,
//! theory/structure.md §6).

/// Stations at x/R = k / (STATION_COUNT - 1), k = 0..STATION_COUNT - 1.
pub const STATION_COUNT: usize = 11;

/// A value at each station (the unit is the quantity's).
pub type StationTable = [f64; STATION_COUNT];

/// The spanwise fraction x/R of station `k` (the grid the variables' descriptions name).
pub fn station_fraction(k: usize) -> f64 {
    k as f64 / (STATION_COUNT - 1) as f64
}

/// Position of station `k` on a blade of `length` (m), m from the root.
pub fn station_x(length: f64, k: usize) -> f64 {
    length * k as f64 / (STATION_COUNT - 1) as f64
}

/// The piecewise-linear interpolant of `table` at `x` (m from the root) on a blade of `length`
/// (m); constant beyond the ends.
pub fn interpolate(table: &StationTable, length: f64, x: f64) -> f64 {
    let r = (x / length * (STATION_COUNT - 1) as f64).clamp(0.0, (STATION_COUNT - 1) as f64);
    let k = (r.floor() as usize).min(STATION_COUNT - 2);
    let t = r - k as f64;
    table[k] * (1.0 - t) + table[k + 1] * t
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The interpolant takes the table's values at the stations, is linear between them and
    /// constant beyond the ends.
    #[test]
    fn interpolation_is_piecewise_linear() {
        let table: StationTable = std::array::from_fn(|k| (k * k) as f64);
        let length = 2.0;
        for (k, v) in table.iter().enumerate() {
            assert!((interpolate(&table, length, station_x(length, k)) - v).abs() < 1e-12);
        }
        let mid = 0.5 * (station_x(length, 3) + station_x(length, 4));
        assert!((interpolate(&table, length, mid) - 12.5).abs() < 1e-12);
        assert_eq!(interpolate(&table, length, -1.0), table[0]);
        assert_eq!(interpolate(&table, length, 3.0), table[STATION_COUNT - 1]);
        // The fractions are the grid's x/R = k/10, bit for bit.
        for k in 0..STATION_COUNT {
            assert_eq!(station_fraction(k), k as f64 / 10.0);
            assert_eq!(station_x(1.0, k), station_fraction(k));
        }
    }
}
