//! Assignment with a cost limit as `lap.lapjv(cost, extend_cost=True, cost_limit=thr)` does it:
//! the r×c costs are embedded in an (r+c)² matrix whose side blocks hold thr/2 and whose corner
//! holds 0, and Jonker-Volgenant solves that. A pair is kept only when it beats leaving both
//! unmatched — an optimal matching, not "Hungarian, then drop the expensive pairs". The solver
//! follows `lap`'s own steps (see `lapjv.rs`), so ties resolve as in the official trackers.

/// Result of an assignment: matched (row, col) in ascending row order, then the unmatched.
#[derive(Debug, Default, Clone, PartialEq, Eq)]
pub struct Assignment {
    pub matches: Vec<(usize, usize)>,
    pub unmatched_rows: Vec<usize>,
    pub unmatched_cols: Vec<usize>,
}

/// `cost` is row-major `rows × cols`.
pub fn linear_assignment(cost: &[f64], rows: usize, cols: usize, limit: f64) -> Assignment {
    debug_assert_eq!(cost.len(), rows * cols);
    if rows == 0 || cols == 0 {
        return Assignment { matches: vec![], unmatched_rows: (0..rows).collect(), unmatched_cols: (0..cols).collect() };
    }
    let n = rows + cols;
    let mut m = vec![limit / 2.0; n * n];
    for i in rows..n {
        m[i * n + cols..(i + 1) * n].fill(0.0);
    }
    for i in 0..rows {
        m[i * n..i * n + cols].copy_from_slice(&cost[i * cols..(i + 1) * cols]);
    }
    let (x, y) = super::lapjv::lapjv(&m, n);
    let mut out = Assignment::default();
    for (i, &j) in x.iter().take(rows).enumerate() {
        if j < cols {
            out.matches.push((i, j));
        } else {
            out.unmatched_rows.push(i);
        }
    }
    out.unmatched_cols = y.iter().take(cols).enumerate().filter(|(_, i)| **i >= rows).map(|(j, _)| j).collect();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn empty_sides_leave_everything_unmatched() {
        let a = linear_assignment(&[], 0, 3, 0.8);
        assert_eq!(a.unmatched_cols, vec![0, 1, 2]);
        let a = linear_assignment(&[], 2, 0, 0.8);
        assert_eq!(a.unmatched_rows, vec![0, 1]);
    }

    #[test]
    fn pairs_at_or_above_the_limit_are_never_kept() {
        let a = linear_assignment(&[0.9, 0.2, 0.3, 0.95], 2, 2, 0.8);
        assert_eq!(a.matches, vec![(0, 1), (1, 0)]);
        let a = linear_assignment(&[0.9, 0.85], 1, 2, 0.8);
        assert!(a.matches.is_empty());
        assert_eq!(a.unmatched_cols, vec![0, 1]);
    }

    #[test]
    fn optimal_not_greedy_and_not_hungarian_then_filter() {
        // Hungarian on the 2x2 minimises the total (0.1 + 0.79 = 0.89 < 0.5 + 0.5 = 1.0), and
        // filtering at 0.6 then keeps one pair. The extended problem prefers both 0.5 pairs
        // (saving 0.1 each against the limit) over 0.1 + unmatched (saving 0.5): it keeps (0,0)=0.1.
        let a = linear_assignment(&[0.1, 0.5, 0.5, 0.79], 2, 2, 0.6);
        assert_eq!(a.matches, vec![(0, 0)]);
        let b = linear_assignment(&[0.45, 0.5, 0.5, 0.9], 2, 2, 0.6);
        // 0.5 + 0.5 saves 0.2; 0.45 alone saves 0.15: both 0.5 pairs win.
        assert_eq!(b.matches, vec![(0, 1), (1, 0)]);
    }
}
