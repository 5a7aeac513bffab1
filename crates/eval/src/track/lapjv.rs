//! Jonker–Volgenant for a dense square cost matrix, run step for step the way the `lap` package
//! (which the official ByteTrack and BoT-SORT call) runs it: the same scan orders, the same strict
//! and non-strict comparisons, the same `LARGE` sentinel. An optimal assignment is rarely unique
//! when costs tie (two boxes with equal IoU, a row of costs at the limit); which optimum comes out
//! decides which track keeps which detection, so matching the reference means following its path,
//! not just reaching an optimum. Checked against `lap.lapjv` on tie-heavy matrices
//! (tests/golden/lap, scripts/lap_golden.py).
//!
//! The phases: column reduction with reduction transfer, two rounds of augmenting row reduction,
//! then augmentation of the remaining free rows along shortest paths (a Dijkstra variant).

/// `lap`'s initial value for column prices and minima.
const LARGE: f64 = 1_000_000.0;

/// Optimal assignment of the `n × n` row-major `cost`: `x[row] = col` and `y[col] = row`.
pub fn lapjv(cost: &[f64], n: usize) -> (Vec<usize>, Vec<usize>) {
    assert_eq!(cost.len(), n * n, "a square matrix");
    if n == 0 {
        return (Vec::new(), Vec::new());
    }
    let mut s = Solver { n, cost, x: vec![-1; n], y: vec![0; n], v: vec![LARGE; n] };
    let mut free = s.column_reduction();
    for _ in 0..2 {
        if free.is_empty() {
            break;
        }
        free = s.augmenting_row_reduction(free);
    }
    if !free.is_empty() {
        s.augment(&free);
    }
    let as_index = |a: Vec<isize>| a.into_iter().map(|k| usize::try_from(k).expect("every row and column assigned")).collect();
    (as_index(s.x), as_index(s.y))
}

struct Solver<'a> {
    n: usize,
    cost: &'a [f64],
    /// Column of each row (-1: free).
    x: Vec<isize>,
    /// Row of each column (-1: free).
    y: Vec<isize>,
    /// Column prices (dual variables).
    v: Vec<f64>,
}

impl Solver<'_> {
    fn c(&self, i: usize, j: usize) -> f64 {
        self.cost[i * self.n + j]
    }

    /// Each column goes to its cheapest row (the first such row); rows that got several columns
    /// keep the highest-numbered one (the columns are dealt out from the last); rows with exactly one pass their slack on to its price.
    fn column_reduction(&mut self) -> Vec<usize> {
        let n = self.n;
        for i in 0..n {
            for j in 0..n {
                let c = self.c(i, j);
                if c < self.v[j] {
                    self.v[j] = c;
                    self.y[j] = i as isize;
                }
            }
        }
        let mut unique = vec![true; n];
        for j in (0..n).rev() {
            let i = self.y[j] as usize;
            if self.x[i] < 0 {
                self.x[i] = j as isize;
            } else {
                unique[i] = false;
                self.y[j] = -1;
            }
        }
        let mut free = Vec::new();
        for i in 0..n {
            if self.x[i] < 0 {
                free.push(i);
            } else if unique[i] {
                let j = self.x[i] as usize;
                let mut min = LARGE;
                for j2 in (0..n).filter(|&j2| j2 != j) {
                    let c = self.c(i, j2) - self.v[j2];
                    if c < min {
                        min = c;
                    }
                }
                self.v[j] -= min;
            }
        }
        free
    }

    /// One round over the free rows: each takes its best column, lowering its price by the gap to
    /// the second best, and the row it displaces is processed next (or in the next round).
    fn augmenting_row_reduction(&mut self, mut free: Vec<usize>) -> Vec<usize> {
        let n = self.n;
        let total = free.len();
        let (mut current, mut new_free, mut rr_cnt) = (0usize, 0usize, 0usize);
        while current < total {
            rr_cnt += 1;
            let free_i = free[current];
            current += 1;
            let (mut j1, mut v1) = (0usize, self.c(free_i, 0) - self.v[0]);
            let (mut j2, mut v2) = (-1isize, LARGE);
            for j in 1..n {
                let c = self.c(free_i, j) - self.v[j];
                if c < v2 {
                    if c >= v1 {
                        v2 = c;
                        j2 = j as isize;
                    } else {
                        v2 = v1;
                        v1 = c;
                        j2 = j1 as isize;
                        j1 = j;
                    }
                }
            }
            let mut i0 = self.y[j1];
            let v1_new = self.v[j1] - (v2 - v1);
            let v1_lowers = v1_new < self.v[j1];
            if rr_cnt < current * n {
                if v1_lowers {
                    self.v[j1] = v1_new;
                } else if i0 >= 0 && j2 >= 0 {
                    j1 = j2 as usize;
                    i0 = self.y[j1];
                }
                if i0 >= 0 {
                    if v1_lowers {
                        current -= 1;
                        free[current] = i0 as usize;
                    } else {
                        free[new_free] = i0 as usize;
                        new_free += 1;
                    }
                }
            } else if i0 >= 0 {
                free[new_free] = i0 as usize;
                new_free += 1;
            }
            self.x[free_i] = j1 as isize;
            self.y[j1] = free_i as isize;
        }
        free.truncate(new_free);
        free
    }

    /// Assign each remaining free row along a shortest augmenting path.
    fn augment(&mut self, free: &[usize]) {
        let n = self.n;
        let mut pred = vec![0usize; n];
        for &free_i in free {
            let mut j = self.find_path(free_i, &mut pred);
            let mut i = usize::MAX;
            let mut steps = 0;
            while i != free_i {
                i = pred[j];
                self.y[j] = i as isize;
                let previous = self.x[i];
                self.x[i] = j as isize;
                j = previous as usize;
                steps += 1;
                assert!(steps <= n, "augmenting path longer than the matrix");
            }
        }
    }

    /// Shortest path from `start` to a free column over reduced costs; updates the prices of the
    /// columns settled before the last minimum and returns the free column reached.
    fn find_path(&mut self, start: usize, pred: &mut [usize]) -> usize {
        let n = self.n;
        let mut cols: Vec<usize> = (0..n).collect();
        let mut d: Vec<f64> = (0..n).map(|j| self.c(start, j) - self.v[j]).collect();
        pred.fill(start);
        let (mut lo, mut hi, mut n_ready) = (0usize, 0usize, 0usize);
        let mut found: Option<usize> = None;
        while found.is_none() {
            if lo == hi {
                n_ready = lo;
                hi = find_minimum(n, lo, &d, &mut cols);
                // The last free column among the minima, as `lap` picks it.
                for &j in &cols[lo..hi] {
                    if self.y[j] < 0 {
                        found = Some(j);
                    }
                }
            }
            if found.is_none() {
                found = self.scan(&mut lo, &mut hi, &mut d, &mut cols, pred);
            }
        }
        // `lo` is where it stood before a scan that ended on a free column (that scan does not
        // write its progress back).
        let mind = d[cols[lo]];
        for &j in &cols[..n_ready] {
            self.v[j] += d[j] - mind;
        }
        found.expect("loop ends with a column")
    }

    /// Relax the TODO columns from the SCAN columns `cols[lo..hi]`; a column reaching the current
    /// minimum joins SCAN, and a free one ends the search (without writing `lo`/`hi` back).
    fn scan(&self, plo: &mut usize, phi: &mut usize, d: &mut [f64], cols: &mut [usize], pred: &mut [usize]) -> Option<usize> {
        let n = self.n;
        let (mut lo, mut hi) = (*plo, *phi);
        while lo != hi {
            let j = cols[lo];
            lo += 1;
            let i = self.y[j] as usize;
            let mind = d[j];
            let h = self.c(i, j) - self.v[j] - mind;
            // As in lapjv's C: the loop starts at `hi` once; moving `hi` inside does not change it.
            #[allow(clippy::mut_range_bound)]
            for k in hi..n {
                let j = cols[k];
                let cred = self.c(i, j) - self.v[j] - h;
                if cred < d[j] {
                    d[j] = cred;
                    pred[j] = i;
                    if cred == mind {
                        if self.y[j] < 0 {
                            return Some(j);
                        }
                        cols[k] = cols[hi];
                        cols[hi] = j;
                        hi += 1;
                    }
                }
            }
        }
        *plo = lo;
        *phi = hi;
        None
    }
}

/// Move the columns of minimal `d` among `cols[lo..]` to `cols[lo..hi]`; returns `hi`.
fn find_minimum(n: usize, lo: usize, d: &[f64], cols: &mut [usize]) -> usize {
    let mut hi = lo + 1;
    let mut mind = d[cols[lo]];
    for k in lo + 1..n {
        let j = cols[k];
        if d[j] <= mind {
            if d[j] < mind {
                hi = lo;
                mind = d[j];
            }
            cols[k] = cols[hi];
            cols[hi] = j;
            hi += 1;
        }
    }
    hi
}

#[cfg(test)]
mod tests {
    use super::lapjv;

    fn total(cost: &[f64], n: usize, x: &[usize]) -> f64 {
        x.iter().enumerate().map(|(i, &j)| cost[i * n + j]).sum()
    }

    /// Brute force over all permutations (small n).
    fn best(cost: &[f64], n: usize) -> f64 {
        fn go(i: usize, n: usize, used: &mut Vec<bool>, acc: f64, cost: &[f64], best: &mut f64) {
            if i == n {
                *best = best.min(acc);
                return;
            }
            for j in 0..n {
                if !used[j] {
                    used[j] = true;
                    go(i + 1, n, used, acc + cost[i * n + j], cost, best);
                    used[j] = false;
                }
            }
        }
        let mut b = f64::INFINITY;
        go(0, n, &mut vec![false; n], 0.0, cost, &mut b);
        b
    }

    #[test]
    fn optimal_and_a_permutation_on_random_tie_heavy_matrices() {
        let mut rng = crate::generate::Rng::new(7);
        for case in 0..3000 {
            let n = 1 + case % 7;
            // Few distinct values: many ties.
            let cost: Vec<f64> = (0..n * n).map(|_| f64::from(rng.below(0, 4)) * 0.25).collect();
            let (x, y) = lapjv(&cost, n);
            for (i, &j) in x.iter().enumerate() {
                assert_eq!(y[j], i, "x and y agree");
            }
            assert!((total(&cost, n, &x) - best(&cost, n)).abs() < 1e-9, "case {case}: {cost:?} -> {x:?}");
        }
    }
}
