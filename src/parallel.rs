//! The core's one way to run independent computations on several cores:
//! the CLI's studies of many surfaces, and within one run the quasi-static
//! start's road positions and an area scan's lines. In WebAssembly (one
//! thread) the items run one after another.
//!
//! The threads are a budget of the whole process, so that maps inside maps
//! (a batch of runs, each with its start) or maps from several callers (a
//! Python program's threads) do not multiply them: a map works on its
//! caller's thread and borrows helper threads only while fewer than the
//! budget are busy; a map started by a thread working for another map runs
//! on that thread alone.

/// `f` of every item, in order. The results are those of a sequential map:
/// each item's `f` runs alone on its item.
#[cfg(target_arch = "wasm32")]
pub fn map_on_all_cores<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    items.iter().map(f).collect()
}

/// `f` of every item, in order, or the error of the first item (in order)
/// that fails, as a sequential pass would give it: the items after it are
/// not started.
#[cfg(target_arch = "wasm32")]
pub fn try_map_on_all_cores<T: Sync, R: Send, E: Send>(
    items: &[T],
    f: impl Fn(&T) -> Result<R, E> + Sync,
) -> Result<Vec<R>, E> {
    items.iter().map(f).collect()
}

#[cfg(not(target_arch = "wasm32"))]
pub use native::{map_on_all_cores, thread_budget, try_map_on_all_cores};

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use std::any::Any;
    use std::cell::Cell;
    use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
    use std::sync::Mutex;

    /// Helper threads the maps of this process keep busy now.
    static HELPERS: AtomicUsize = AtomicUsize::new(0);

    thread_local! {
        /// Set while this thread works for a map: maps it starts then run
        /// here alone.
        static IN_MAP: Cell<bool> = const { Cell::new(false) };
    }

    /// Threads the maps of this process may keep busy at once, the callers'
    /// own included: `TEXROLL_THREADS` if it is set to a whole number ≥ 1
    /// (the Spark job sets 1: its tasks are the parallelism), else the
    /// machine's cores.
    pub fn thread_budget() -> usize {
        std::env::var("TEXROLL_THREADS")
            .ok()
            .and_then(|v| v.trim().parse::<usize>().ok())
            .filter(|&n| n >= 1)
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
    }

    /// Takes up to `wanted` helper slots of the budget; returns how many.
    fn reserve(wanted: usize) -> usize {
        let limit = thread_budget().saturating_sub(1);
        let mut taken = 0;
        let _ = HELPERS.fetch_update(Ordering::AcqRel, Ordering::Acquire, |busy| {
            taken = wanted.min(limit.saturating_sub(busy));
            Some(busy + taken)
        });
        taken
    }

    /// Runs `f` with this thread marked as working for a map.
    fn in_map<R>(f: impl FnOnce() -> R) -> R {
        let before = IN_MAP.with(|m| m.replace(true));
        let r = catch_unwind(AssertUnwindSafe(f));
        IN_MAP.with(|m| m.set(before));
        r.unwrap_or_else(|payload| resume_unwind(payload))
    }

    /// `f` of every item, in order, with the items shared out from one
    /// queue (long and short jobs balance) over the caller's thread and the
    /// helpers the budget allows ([`thread_budget`]). The results are those
    /// of a sequential map: each item's `f` runs alone on its item. A panic
    /// in `f` is raised again on the caller's thread with its own message,
    /// that of the first item in order that panicked.
    pub fn map_on_all_cores<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
        map_until(items, f, |_| false)
    }

    /// `f` of every item, in order, or the error of the first item (in
    /// order) that fails, as a sequential pass would give it. Items are
    /// taken in order and none after a failure, so every item before the
    /// first failure has run, and the lowest failing one is among them.
    pub fn try_map_on_all_cores<T: Sync, R: Send, E: Send>(
        items: &[T],
        f: impl Fn(&T) -> Result<R, E> + Sync,
    ) -> Result<Vec<R>, E> {
        map_until(items, f, Result::is_err).into_iter().collect()
    }

    /// The map, which stops taking items after one whose result `stop`s it
    /// (or which panics); the results end there.
    fn map_until<T: Sync, R: Send>(
        items: &[T],
        f: impl Fn(&T) -> R + Sync,
        stop: impl Fn(&R) -> bool + Sync,
    ) -> Vec<R> {
        let sequential = |items: &[T]| {
            let mut out = Vec::with_capacity(items.len());
            for item in items {
                let r = f(item);
                let done = stop(&r);
                out.push(r);
                if done {
                    break;
                }
            }
            out
        };
        if items.len() < 2 || IN_MAP.with(Cell::get) {
            return sequential(items);
        }
        let helpers = reserve(items.len() - 1);
        if helpers == 0 {
            return in_map(|| sequential(items));
        }
        type Outcome<R> = Result<R, Box<dyn Any + Send>>;
        let out: Mutex<Vec<Option<Outcome<R>>>> = Mutex::new((0..items.len()).map(|_| None).collect());
        let next = AtomicUsize::new(0);
        let failed = AtomicBool::new(false);
        let work = || {
            in_map(|| loop {
                let k = next.fetch_add(1, Ordering::Relaxed);
                if k >= items.len() || failed.load(Ordering::Relaxed) {
                    break;
                }
                let r = catch_unwind(AssertUnwindSafe(|| f(&items[k])));
                failed.fetch_or(r.as_ref().map_or(true, &stop), Ordering::Relaxed);
                out.lock().unwrap_or_else(|p| p.into_inner())[k] = Some(r);
            })
        };
        std::thread::scope(|scope| {
            for _ in 0..helpers {
                // A thread the system refuses leaves its items to the others.
                let _ = std::thread::Builder::new().spawn_scoped(scope, work);
            }
            work();
        });
        HELPERS.fetch_sub(helpers, Ordering::AcqRel);
        // The items are taken in order, so those left untaken (None) come
        // after every taken one, the one that stopped the map included.
        let mut values = Vec::with_capacity(items.len());
        for r in out
            .into_inner()
            .unwrap_or_else(|p| p.into_inner())
            .into_iter()
            .flatten()
        {
            match r {
                Ok(v) => {
                    let done = stop(&v);
                    values.push(v);
                    if done {
                        break;
                    }
                }
                Err(payload) => resume_unwind(payload),
            }
        }
        values
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    /// The map is the sequential map, nested maps included.
    #[test]
    fn maps_are_sequential_maps() {
        let items: Vec<u64> = (0..40).collect();
        let nested = map_on_all_cores(&items, |&i| map_on_all_cores(&items, |&j| i * 100 + j));
        let plain: Vec<Vec<u64>> = items
            .iter()
            .map(|&i| items.iter().map(|&j| i * 100 + j).collect())
            .collect();
        assert_eq!(nested, plain);
    }

    /// The first failing item's error, as a sequential pass gives it.
    #[test]
    fn the_first_failure_in_order_is_reported() {
        let items: Vec<usize> = (0..64).collect();
        let r = try_map_on_all_cores(&items, |&i| if i % 20 == 7 { Err(i) } else { Ok(i) });
        assert_eq!(r, Err(7));
        assert_eq!(try_map_on_all_cores(&items, |&i| Ok::<_, ()>(i)), Ok(items.clone()));
    }

    /// A panic in an item reaches the caller with its own message, and
    /// the budget's helpers are given back.
    #[test]
    fn a_panic_keeps_its_message() {
        let items: Vec<usize> = (0..16).collect();
        let caught = std::panic::catch_unwind(|| {
            map_on_all_cores(&items, |&i| {
                assert!(i != 5, "item {i} is bad");
                i
            })
        })
        .expect_err("item 5 panics");
        let message = caught.downcast_ref::<String>().cloned().unwrap_or_default();
        assert_eq!(message, "item 5 is bad");
        assert_eq!(map_on_all_cores(&items, |&i| i), items, "the map works after it");
    }
}
