//! scipy's `linear_sum_assignment` as TrackEval calls it, made cheap to call 50,000 times.
//!
//! [`Assigner::minimise`] is scipy's `rectangular_lsap.cpp` (Crouse's shortest augmenting path)
//! step for step — the same float operations in the same order, the same tie rules — so where
//! several assignments are optimal it returns the one scipy returns; its buffers live between
//! calls. [`Assigner::assign_positive`] answers TrackEval's question (which positive pairs
//! does scipy match?) without the search wherever the answer is unique, which on real
//! sequences is most frames: boxes overlap in small groups.

/// Scratch space for scipy's algorithm, kept between calls.
#[derive(Debug, Default)]
pub struct Assigner {
    cost: Vec<f64>,
    u: Vec<f64>,
    v: Vec<f64>,
    shortest: Vec<f64>,
    path: Vec<usize>,
    col4row: Vec<usize>,
    row4col: Vec<usize>,
    sr: Vec<bool>,
    sc: Vec<bool>,
    remaining: Vec<usize>,
    order: Vec<usize>,
    negated: Vec<f64>,
    pairs: Vec<(usize, usize)>,
    parent: Vec<usize>,
    grouped: Vec<(usize, usize)>,
    group_rows: Vec<usize>,
    group_cols: Vec<usize>,
    /// Per column: (best score, its edge, second score), for [`Self::bests_decide`].
    col_best: Vec<(f64, usize, f64)>,
    taken: Vec<bool>,
    /// How many `assign_positive` calls needed scipy's search over the whole matrix.
    pub full_searches: usize,
}

/// scipy's -1.
const NONE: usize = usize::MAX;

/// `v` as `n` copies of `x`, its allocation kept.
fn reset<T: Clone>(v: &mut Vec<T>, n: usize, x: T) {
    v.clear();
    v.resize(n, x);
}

impl Assigner {
    /// scipy's `linear_sum_assignment(cost)` for a row-major `rows × cols` matrix of finite
    /// values: `out` gets the pairs in ascending row order.
    pub fn minimise(&mut self, cost: &[f64], rows: usize, cols: usize, out: &mut Vec<(usize, usize)>) {
        out.clear();
        if rows == 0 || cols == 0 {
            return;
        }
        // With more rows than columns scipy solves the transpose.
        let transpose = cols < rows;
        let (nr, nc) = if transpose { (cols, rows) } else { (rows, cols) };
        self.cost.clear();
        if transpose {
            self.cost.extend((0..cols).flat_map(|j| (0..rows).map(move |i| (i, j))).map(|(i, j)| cost[i * cols + j]));
        } else {
            self.cost.extend_from_slice(cost);
        }
        self.solve(nr, nc);
        if transpose {
            // scipy's argsort of col4row: rows of the original in ascending order.
            self.order.clear();
            self.order.extend(0..nr);
            let col4row = &self.col4row;
            self.order.sort_unstable_by_key(|&k| col4row[k]);
            out.extend(self.order.iter().map(|&k| (col4row[k], k)));
        } else {
            out.extend((0..nr).map(|i| (i, self.col4row[i])));
        }
    }

    /// Of scipy's `linear_sum_assignment(-score)` for a matrix given by its positive entries
    /// `edges` (row, column, score) in row-major order, every other entry 0, the pairs whose
    /// score is positive: `out` gets their indices into `edges`, in row order. Every pair
    /// TrackEval keeps after its `score > 0 + eps`-style filters is among them.
    ///
    /// Those pairs always form a maximum-weight matching of the positive pairs (zero pairs add
    /// nothing, and any matching extends to a full assignment with them). Where that matching
    /// is unique it is scipy's answer whatever order scipy searches in, so it is found per
    /// connected group of overlapping boxes (usually a handful) by scipy's search on the group
    /// alone, and kept if the search's dual values prove it unique ([`Self::solve_group`]).
    /// A group they do not prove unique — a tie within 1e-9 of the largest score, where
    /// scipy's search order decides — sends the whole matrix to scipy's search.
    pub fn assign_positive(&mut self, edges: &[(usize, usize, f64)], rows: usize, cols: usize, out: &mut Vec<usize>) {
        out.clear();
        let largest = edges.iter().fold(1.0f64, |m, e| m.max(e.2));
        if self.bests_decide(edges, cols, 1e-9 * largest, out) || self.groups_decide(edges, rows, cols, 1e-9 * largest, out) {
            return;
        }
        self.full_searches += 1;
        let mut negated = std::mem::take(&mut self.negated);
        reset(&mut negated, rows * cols, 0.0);
        for &(i, j, s) in edges {
            negated[i * cols + j] = -s;
        }
        let mut pairs = std::mem::take(&mut self.pairs);
        self.minimise(&negated, rows, cols, &mut pairs);
        // What the groups decided before one failed is dropped: the search answers for all.
        out.clear();
        out.extend(pairs.iter().filter_map(|&(i, j)| edges.binary_search_by(|e| (e.0, e.1).cmp(&(i, j))).ok()));
        self.negated = negated;
        self.pairs = pairs;
    }

    /// The unique best matching when every row's best pair beats its other pairs (and no
    /// pair, 0) by more than `margin` and no two rows pick one column: each row then gets
    /// the most it can, and any other matching loses more than `margin` on some row. The
    /// same for columns. One pass over the edges; sparse frames are nearly all decided so.
    fn bests_decide(&mut self, edges: &[(usize, usize, f64)], cols: usize, margin: f64, out: &mut Vec<usize>) -> bool {
        out.clear();
        reset(&mut self.col_best, cols, (0.0, usize::MAX, 0.0));
        reset(&mut self.taken, cols, false);
        let mut rows_decide = true;
        let mut e = 0;
        while e < edges.len() {
            let row = edges[e].0;
            let (mut best, mut second) = (e, 0.0f64);
            while e < edges.len() && edges[e].0 == row {
                let (_, j, score) = edges[e];
                if score > edges[best].2 {
                    second = second.max(edges[best].2);
                    best = e;
                } else if e != best {
                    second = second.max(score);
                }
                let c = &mut self.col_best[j];
                if score > c.0 {
                    *c = (score, e, c.0);
                } else {
                    c.2 = c.2.max(score);
                }
                e += 1;
            }
            if rows_decide {
                let j = edges[best].1;
                rows_decide = edges[best].2 - second > margin && !self.taken[j];
                self.taken[j] = true;
                out.push(best);
            }
        }
        if rows_decide {
            return true;
        }
        out.clear();
        let columns = self.col_best.iter().filter(|c| c.1 != usize::MAX);
        if !columns.clone().all(|c| c.0 - c.2 > margin) {
            return false;
        }
        out.extend(columns.map(|c| c.1));
        out.sort_unstable();
        // Two columns picking one row.
        out.windows(2).all(|w| edges[w[0]].0 != edges[w[1]].0) || {
            out.clear();
            false
        }
    }

    /// The unique best matching of `edges`, group by group, into `out` (edge indices, row
    /// order); `false` when some group's best is not proven unique by `margin`.
    fn groups_decide(&mut self, edges: &[(usize, usize, f64)], rows: usize, cols: usize, margin: f64, out: &mut Vec<usize>) -> bool {
        // Union–find over rows (0..rows) and columns (rows..): a group is a connected set.
        let parent = &mut self.parent;
        parent.clear();
        fn root(parent: &mut [usize], mut x: usize) -> usize {
            while parent[x] != x {
                parent[x] = parent[parent[x]];
                x = parent[x];
            }
            x
        }
        parent.extend(0..rows + cols);
        for &(i, j, _) in edges {
            let (a, b) = (root(parent, i), root(parent, rows + j));
            parent[a.max(b)] = a.min(b);
        }
        // Sorted by (group, edge): inside a group the edges stay in row order.
        let mut grouped = std::mem::take(&mut self.grouped);
        grouped.clear();
        grouped.extend(edges.iter().enumerate().map(|(e, &(i, _, _))| (root(parent, i), e)));
        grouped.sort_unstable();
        let mut start = 0;
        let mut decided = true;
        while start < grouped.len() && decided {
            let group = grouped[start].0;
            let end = start + grouped[start..].iter().take_while(|g| g.0 == group).count();
            if end - start == 1 {
                out.push(grouped[start].1);
            } else {
                decided = self.solve_group(edges, &grouped[start..end], margin, out);
            }
            start = end;
        }
        self.grouped = grouped;
        out.sort_unstable();
        decided
    }

    /// One group's best matching by scipy's search on the group alone, into `out`, if the
    /// search's dual values prove it unique: every positive pair left out costs more than
    /// `margin` (its reduced cost). Any other matching, extended to a full assignment, costs
    /// at least scipy's optimum plus the reduced costs of its pairs, so it is worse by more
    /// than `margin` if it uses such a pair, and worse by a positive score if it only drops
    /// pairs: the optimum of the whole matrix, scipy's included, must hold exactly these.
    fn solve_group(&mut self, edges: &[(usize, usize, f64)], group: &[(usize, usize)], margin: f64, out: &mut Vec<usize>) -> bool {
        self.group_rows.clear();
        self.group_rows.extend(group.iter().map(|g| edges[g.1].0));
        self.group_rows.dedup();
        self.group_cols.clear();
        self.group_cols.extend(group.iter().map(|g| edges[g.1].1));
        self.group_cols.sort_unstable();
        self.group_cols.dedup();
        let (gr, gc) = (self.group_rows.len(), self.group_cols.len());
        let transpose = gc < gr;
        let (nr, nc) = if transpose { (gc, gr) } else { (gr, gc) };
        let place = |rows: &[usize], cols: &[usize], e: &(usize, usize, f64)| {
            let (r, c) = (rows.binary_search(&e.0).expect("a group row"), cols.binary_search(&e.1).expect("a group column"));
            if transpose { (c, r) } else { (r, c) }
        };
        reset(&mut self.cost, nr * nc, 0.0);
        for g in group {
            let (a, b) = place(&self.group_rows, &self.group_cols, &edges[g.1]);
            self.cost[a * nc + b] = -edges[g.1].2;
        }
        self.solve(nr, nc);
        let first = out.len();
        for g in group {
            let (a, b) = place(&self.group_rows, &self.group_cols, &edges[g.1]);
            if self.col4row[a] == b {
                out.push(g.1);
            } else if self.cost[a * nc + b] - self.u[a] - self.v[b] <= margin {
                out.truncate(first);
                return false;
            }
        }
        true
    }

    /// scipy's main loop over `self.cost` (`nr ≤ nc`), leaving `col4row`.
    fn solve(&mut self, nr: usize, nc: usize) {
        reset(&mut self.u, nr, 0.0);
        reset(&mut self.v, nc, 0.0);
        reset(&mut self.shortest, nc, f64::INFINITY);
        reset(&mut self.path, nc, NONE);
        reset(&mut self.col4row, nr, NONE);
        reset(&mut self.row4col, nc, NONE);
        reset(&mut self.sr, nr, false);
        reset(&mut self.sc, nc, false);
        reset(&mut self.remaining, nc, NONE);
        for cur_row in 0..nr {
            let (sink, min_val) = self.augmenting_path(nc, cur_row);
            // Finite costs always leave a path.
            debug_assert_ne!(sink, NONE);
            self.u[cur_row] += min_val;
            for i in 0..nr {
                if self.sr[i] && i != cur_row {
                    self.u[i] += min_val - self.shortest[self.col4row[i]];
                }
            }
            for j in 0..nc {
                if self.sc[j] {
                    self.v[j] -= min_val - self.shortest[j];
                }
            }
            let mut j = sink;
            loop {
                let i = self.path[j];
                self.row4col[j] = i;
                std::mem::swap(&mut self.col4row[i], &mut j);
                if i == cur_row {
                    break;
                }
            }
        }
    }

    /// scipy's `augmenting_path`: (sink, minVal).
    fn augmenting_path(&mut self, nc: usize, mut i: usize) -> (usize, f64) {
        let mut min_val = 0.0;
        let mut num_remaining = nc;
        // In reverse order, as scipy fills it (a constant matrix gives the identity).
        for (it, r) in self.remaining.iter_mut().enumerate() {
            *r = nc - it - 1;
        }
        self.sr.fill(false);
        self.sc.fill(false);
        self.shortest.fill(f64::INFINITY);
        let mut sink = NONE;
        while sink == NONE {
            let mut index = NONE;
            let mut lowest = f64::INFINITY;
            self.sr[i] = true;
            let row = &self.cost[i * nc..(i + 1) * nc];
            let ui = self.u[i];
            for it in 0..num_remaining {
                let j = self.remaining[it];
                let r = min_val + row[j] - ui - self.v[j];
                if r < self.shortest[j] {
                    self.path[j] = i;
                    self.shortest[j] = r;
                }
                // Among equal minima, one that ends the path (an unassigned column) wins.
                if self.shortest[j] < lowest || (self.shortest[j] == lowest && self.row4col[j] == NONE) {
                    lowest = self.shortest[j];
                    index = it;
                }
            }
            min_val = lowest;
            if min_val == f64::INFINITY {
                return (NONE, min_val);
            }
            let j = self.remaining[index];
            if self.row4col[j] == NONE {
                sink = j;
            } else {
                i = self.row4col[j];
            }
            self.sc[j] = true;
            num_remaining -= 1;
            self.remaining[index] = self.remaining[num_remaining];
        }
        (sink, min_val)
    }
}

#[cfg(test)]
mod tests {
    use super::Assigner;
    use proptest::prelude::*;

    /// `assign_positive` on a dense matrix: the (row, column) pairs it keeps.
    fn positive_pairs(a: &mut Assigner, score: &[f64], rows: usize, cols: usize) -> Vec<(usize, usize)> {
        let edges: Vec<(usize, usize, f64)> = (0..rows * cols).filter(|&x| score[x] > 0.0).map(|x| (x / cols, x % cols, score[x])).collect();
        let mut chosen = Vec::new();
        a.assign_positive(&edges, rows, cols, &mut chosen);
        chosen.iter().map(|&e| (edges[e].0, edges[e].1)).collect()
    }

    /// The `lsap` crate (a port of scipy's code by others) as the reference.
    fn reference(cost: &[f64], rows: usize, cols: usize) -> Vec<(usize, usize)> {
        let (r, c) = lsap::solve(rows, cols, &cost.to_vec(), false).unwrap();
        r.into_iter().zip(c).collect()
    }

    #[test]
    fn overlapping_boxes_are_decided_without_the_whole_search_and_ties_are_not() {
        // Two people, two tracker boxes, each box overlapping both: the best pairing is clear.
        let score = [0.9, 0.2, 0.3, 0.8];
        let mut a = Assigner::default();
        let out = positive_pairs(&mut a, &score, 2, 2);
        assert_eq!((out, a.full_searches), (vec![(0, 0), (1, 1)], 0));
        // A tie (0.5 + 0.5 = 0.5 + 0.5): scipy's order decides, so scipy's search runs.
        let out = positive_pairs(&mut a, &[0.5, 0.5, 0.5, 0.5], 2, 2);
        assert_eq!(a.full_searches, 1);
        assert_eq!(out, reference(&[-0.5; 4], 2, 2));
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        /// Random matrices with many ties (a few distinct values, zeros) and either shape.
        #[test]
        fn equals_scipys_algorithm(rows in 1usize..9, cols in 1usize..9, seed in prop::collection::vec(0u8..6, 81)) {
            let cost: Vec<f64> = (0..rows * cols).map(|k| -f64::from(seed[k]) * 0.25).collect();
            let mut a = Assigner::default();
            let mut out = Vec::new();
            a.minimise(&cost, rows, cols, &mut out);
            prop_assert_eq!(&out, &reference(&cost, rows, cols));
            // The buffers left from a call of another shape change nothing.
            a.minimise(&cost[..cols], 1, cols, &mut out);
            a.minimise(&cost, rows, cols, &mut out);
            prop_assert_eq!(&out, &reference(&cost, rows, cols));
            let score: Vec<f64> = cost.iter().map(|c| -c).collect();
            let out = positive_pairs(&mut a, &score, rows, cols);
            let want: Vec<(usize, usize)> = reference(&cost, rows, cols).into_iter().filter(|&(i, j)| score[i * cols + j] > 0.0).collect();
            prop_assert_eq!(out, want);
        }

        /// Denser scores of many distinct values: groups of several boxes, decided alone.
        #[test]
        fn groups_decided_alone_equal_the_search(rows in 1usize..10, cols in 1usize..10, cells in prop::collection::vec((any::<bool>(), 1u32..100_000), 100)) {
            let score: Vec<f64> = (0..rows * cols).map(|k| if cells[k].0 && cells[(k + 7) % 100].0 { f64::from(cells[k].1) / 1e5 } else { 0.0 }).collect();
            let cost: Vec<f64> = score.iter().map(|s| -s).collect();
            let want: Vec<(usize, usize)> = reference(&cost, rows, cols).into_iter().filter(|&(i, j)| score[i * cols + j] > 0.0).collect();
            prop_assert_eq!(positive_pairs(&mut Assigner::default(), &score, rows, cols), want);
        }

        /// Sparse positive scores: groups of one or two pairs.
        #[test]
        fn the_shortcut_equals_the_search(rows in 1usize..12, cols in 1usize..12, hits in prop::collection::vec((0usize..12, 0usize..12, 1u32..1000), 0..8)) {
            let mut score = vec![0.0; rows * cols];
            for (i, j, s) in hits {
                if i < rows && j < cols {
                    score[i * cols + j] = f64::from(s) / 1000.0;
                }
            }
            let cost: Vec<f64> = score.iter().map(|s| -s).collect();
            let want: Vec<(usize, usize)> = reference(&cost, rows, cols).into_iter().filter(|&(i, j)| score[i * cols + j] > 0.0).collect();
            prop_assert_eq!(positive_pairs(&mut Assigner::default(), &score, rows, cols), want);
        }
    }
}
