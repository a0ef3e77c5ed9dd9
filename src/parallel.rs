//! The core's one way to run independent computations on all cores: the
//! CLI's studies of many surfaces, and the quasi-static start's road
//! positions within one run. In WebAssembly (one thread) the items run one
//! after another.

#[cfg(not(target_arch = "wasm32"))]
use std::sync::atomic::{AtomicUsize, Ordering};
#[cfg(not(target_arch = "wasm32"))]
use std::sync::Mutex;

/// `f` of every item, in order, with the items shared out over the
/// machine's cores from one queue (long and short jobs balance). The
/// results are those of a sequential map: each item's `f` runs alone on
/// its item.
#[cfg(target_arch = "wasm32")]
pub fn map_on_all_cores<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    items.iter().map(f).collect()
}

/// `f` of every item, in order, with the items shared out over the
/// machine's cores from one queue (long and short jobs balance). The
/// results are those of a sequential map: each item's `f` runs alone on
/// its item.
#[cfg(not(target_arch = "wasm32"))]
pub fn map_on_all_cores<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let out: Mutex<Vec<Option<R>>> = Mutex::new((0..items.len()).map(|_| None).collect());
    let next = AtomicUsize::new(0);
    let workers = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(items.len());
    std::thread::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::Relaxed);
                if k >= items.len() {
                    break;
                }
                let r = f(&items[k]);
                out.lock().expect("no worker panicked holding the lock")[k] = Some(r);
            });
        }
    });
    out.into_inner()
        .expect("no worker panicked holding the lock")
        .into_iter()
        .map(|r| r.expect("every item was taken by a worker"))
        .collect()
}
