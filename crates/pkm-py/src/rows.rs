//! The row loop of every vectorized call: sequential, or over rayon's threads with the
//! `parallel` feature. Each row is evaluated independently, so the results are the same.

/// `f(i)` for every row `i` in `0..n`, in order.
pub fn map<T: Send, F: Fn(usize) -> T + Sync + Send>(n: usize, f: F) -> Vec<T> {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        (0..n).into_par_iter().map(f).collect()
    }
    #[cfg(not(feature = "parallel"))]
    {
        (0..n).map(f).collect()
    }
}

/// The first failure of `results`, with its row: `strict` calls raise it.
pub fn first_error<T, E>(results: &[Result<T, E>]) -> Option<(usize, &E)> {
    results
        .iter()
        .enumerate()
        .find_map(|(i, r)| r.as_ref().err().map(|e| (i, e)))
}

/// Results of width `W` per row, flattened row-major with the failed rows zero, their mask,
/// and the first failure.
pub struct Masked<E> {
    /// Row-major values (`W` per row).
    pub values: Vec<f64>,
    /// Whether each row succeeded.
    pub ok: Vec<bool>,
    /// The first failure and its row.
    pub first_error: Option<(usize, E)>,
}

/// Splits per-row results into [`Masked`] columns.
pub fn masked<const W: usize, E>(results: Vec<Result<[f64; W], E>>) -> Masked<E> {
    let mut out = Masked {
        values: Vec::with_capacity(results.len() * W),
        ok: Vec::with_capacity(results.len()),
        first_error: None,
    };
    for (i, r) in results.into_iter().enumerate() {
        match r {
            Ok(v) => {
                out.values.extend(v);
                out.ok.push(true);
            }
            Err(e) => {
                out.values.extend([0.0; W]);
                out.ok.push(false);
                if out.first_error.is_none() {
                    out.first_error = Some((i, e));
                }
            }
        }
    }
    out
}
