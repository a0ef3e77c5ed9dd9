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
//!
//! Work that is a long sequence of short parallel parts (an area run's time
//! steps) instead keeps one helper of the budget for its duration
//! ([`with_second_core`]) and hands it the second half of each part
//! ([`join`]).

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

/// `f()`: in WebAssembly there is one thread, and [`join`] runs its two
/// parts one after the other.
#[cfg(target_arch = "wasm32")]
pub fn with_second_core<R>(f: impl FnOnce() -> R) -> R {
    f()
}

/// No second core in WebAssembly.
#[cfg(target_arch = "wasm32")]
pub fn has_second_core() -> bool {
    false
}

/// `(a(), b())`, one after the other.
#[cfg(target_arch = "wasm32")]
pub fn join<RA, RB: Send + 'static>(a: impl FnOnce() -> RA, b: impl FnOnce() -> RB + Send + 'static) -> (RA, RB) {
    (a(), b())
}

/// `f` of every item, in order, on the one thread.
#[cfg(target_arch = "wasm32")]
pub fn map_in_turns<T, R, F>(items: Vec<T>, f: F) -> Vec<R>
where
    T: Send + Sync + 'static,
    R: Send + 'static,
    F: Fn(&T) -> R + Send + Sync + 'static,
{
    items.iter().map(f).collect()
}

/// `fill(0..units, out)`: one thread fills every unit.
#[cfg(target_arch = "wasm32")]
pub fn fill_in_turns<T, F>(out: &mut [T], unit_len: usize, fill: F)
where
    T: Copy + Default + Send + 'static,
    F: Fn(std::ops::Range<usize>, &mut [T]) + Send + Sync + 'static,
{
    debug_assert!(unit_len > 0, "a unit holds at least one value");
    fill(0..out.len() / unit_len.max(1), out)
}

/// Multiply-adds above which a step's part is worth sharing with a second
/// core (the separable products' rows, the belt's modal stages): about
/// 5 µs of work, several times what handing half of it over costs.
pub const SHARE_MULTIPLY_ADDS: usize = 15_000;

/// Whether work of `multiply_adds` is worth sharing: it passes
/// [`SHARE_MULTIPLY_ADDS`], and this thread has a second core free
/// ([`has_second_core`]).
pub fn worth_sharing(multiply_adds: usize) -> bool {
    multiply_adds >= SHARE_MULTIPLY_ADDS && has_second_core()
}

#[cfg(not(target_arch = "wasm32"))]
pub use native::{
    fill_in_turns, has_second_core, join, map_in_turns, map_on_all_cores, thread_budget, try_map_on_all_cores,
    with_second_core,
};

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

    /// A part for the second core, and what it gives back (or its panic).
    type Job = Box<dyn FnOnce() -> Box<dyn Any + Send> + Send>;
    type Done = Result<Box<dyn Any + Send>, Box<dyn Any + Send>>;

    /// What a thread and its second core share: one part at a time, posted
    /// by the thread and taken by whichever of the two gets to it first.
    #[derive(Default)]
    struct Exchange {
        part: Mutex<Option<Job>>,
        posted: AtomicBool,
        result: Mutex<Option<Done>>,
        finished: AtomicBool,
        /// The helper is parked (or about to park): a post unparks it.
        parked: AtomicBool,
        closed: AtomicBool,
    }

    /// This thread's second core while it has one.
    struct SecondCore {
        exchange: std::sync::Arc<Exchange>,
        helper: std::thread::Thread,
        /// A part is out (a join within a join's own part runs alone).
        out: Cell<bool>,
    }

    thread_local! {
        static SECOND_CORE: std::cell::RefCell<Option<SecondCore>> = const { std::cell::RefCell::new(None) };
    }

    /// A lock that a panic elsewhere does not poison for us: the data
    /// behind it (a part, a result) is whole either way.
    fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
        m.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Waits until `ready` without sleeping: a spin, then yields to the
    /// other threads. A part takes microseconds, and waking a sleeping
    /// thread costs as much (docs/performance.md, "The time steps on two
    /// cores").
    fn wait_until(ready: impl Fn() -> bool) {
        let mut spins = 0u32;
        while !ready() {
            if spins < 1 << 10 {
                spins += 1;
                std::hint::spin_loop();
            } else {
                std::thread::yield_now();
            }
        }
    }

    /// How long the second core waits busily for the next part before it
    /// parks: longer than the gaps between a step's parts and between the
    /// steps of an area run (a whole step of the default area takes about
    /// 1.3 ms on one core).
    const IDLE_BEFORE_PARKING: std::time::Duration = std::time::Duration::from_millis(1);

    /// The second core's loop: takes posted parts until the exchange
    /// closes. Between parts it waits busily for a while (a step's parts
    /// come microseconds apart, its steps a fraction of a millisecond),
    /// then parks, so that when it is not needed it leaves its core to
    /// other threads; a part posted while it wakes is taken back by its
    /// poster. (Parking after 10 µs instead had half the parts of an area
    /// run taken back, and the run slower: docs/performance.md.)
    fn second_core(exchange: &Exchange) {
        IN_MAP.with(|m| m.set(true));
        let ready = || exchange.posted.load(Ordering::SeqCst) || exchange.closed.load(Ordering::SeqCst);
        loop {
            let idle_since = std::time::Instant::now();
            while !ready() {
                if idle_since.elapsed() < IDLE_BEFORE_PARKING {
                    std::hint::spin_loop();
                } else {
                    exchange.parked.store(true, Ordering::SeqCst);
                    if !ready() {
                        std::thread::park_timeout(std::time::Duration::from_millis(5));
                    }
                    exchange.parked.store(false, Ordering::SeqCst);
                }
            }
            if exchange.closed.load(Ordering::SeqCst) {
                return;
            }
            let part = {
                let mut slot = lock(&exchange.part);
                exchange.posted.store(false, Ordering::SeqCst);
                slot.take()
            };
            if let Some(part) = part {
                let done = catch_unwind(AssertUnwindSafe(part));
                *lock(&exchange.result) = Some(done);
                exchange.finished.store(true, Ordering::Release);
            }
        }
    }

    /// `f()`, with a helper thread of the budget ([`thread_budget`]) that
    /// may take the second part of every [`join`] on this thread while `f`
    /// runs, when the budget has one free; else `f()` alone.
    ///
    /// For work that is a long sequence of short parallel parts (a run's
    /// time steps, where a map would start threads for each). The helper
    /// waits for parts busily for a moment after each, then parks. A part
    /// it has not taken by the time this thread is done with its own, this
    /// thread takes back (as rayon's join does; Blumofe and Leiserson
    /// 1999), so a helper that is parked or not scheduled delays nothing.
    /// One it has taken and then loses its core for delays the join by that
    /// while.
    pub fn with_second_core<R>(f: impl FnOnce() -> R) -> R {
        let has_one = SECOND_CORE.with(|c| c.borrow().is_some());
        if IN_MAP.with(Cell::get) || has_one || reserve(1) == 0 {
            return f();
        }
        let exchange = std::sync::Arc::new(Exchange::default());
        let theirs = std::sync::Arc::clone(&exchange);
        let spawned = std::thread::Builder::new()
            .name("texroll-second-core".into())
            .spawn(move || second_core(&theirs));
        let Ok(handle) = spawned else {
            HELPERS.fetch_sub(1, Ordering::AcqRel);
            return f();
        };
        SECOND_CORE.with(|c| {
            *c.borrow_mut() = Some(SecondCore {
                exchange: std::sync::Arc::clone(&exchange),
                helper: handle.thread().clone(),
                out: Cell::new(false),
            })
        });
        let r = catch_unwind(AssertUnwindSafe(f));
        SECOND_CORE.with(|c| c.borrow_mut().take());
        exchange.closed.store(true, Ordering::SeqCst);
        handle.thread().unpark();
        let _ = handle.join();
        HELPERS.fetch_sub(1, Ordering::AcqRel);
        r.unwrap_or_else(|payload| resume_unwind(payload))
    }

    /// Whether this thread runs a [`with_second_core`] closure that got its
    /// helper, and no part of a [`join`] is out with it (within a join's
    /// own part a join runs alone): callers split their work only then.
    pub fn has_second_core() -> bool {
        SECOND_CORE.with(|c| c.borrow().as_ref().is_some_and(|core| !core.out.get()))
    }

    /// `(a(), b())`: `b` offered to the second core of
    /// [`with_second_core`] while `a` runs here, when this thread has one;
    /// else one after the other. Each part computes the same wherever it
    /// runs, so the results are the same. A panic in either is raised again
    /// here, after both are done.
    pub fn join<RA, RB: Send + 'static>(a: impl FnOnce() -> RA, b: impl FnOnce() -> RB + Send + 'static) -> (RA, RB) {
        let core = SECOND_CORE.with(|c| {
            c.borrow()
                .as_ref()
                .filter(|core| !core.out.replace(true))
                .map(|core| (std::sync::Arc::clone(&core.exchange), core.helper.clone()))
        });
        let Some((exchange, helper)) = core else {
            return (a(), b());
        };
        *lock(&exchange.part) = Some(Box::new(move || Box::new(b()) as Box<dyn Any + Send>));
        exchange.posted.store(true, Ordering::SeqCst);
        if exchange.parked.load(Ordering::SeqCst) {
            helper.unpark();
        }
        let ra = catch_unwind(AssertUnwindSafe(a));
        let untaken = {
            let mut slot = lock(&exchange.part);
            let part = slot.take();
            if part.is_some() {
                exchange.posted.store(false, Ordering::SeqCst);
            }
            part
        };
        let rb = match untaken {
            Some(part) => catch_unwind(AssertUnwindSafe(part)),
            None => {
                wait_until(|| exchange.finished.load(Ordering::Acquire));
                exchange.finished.store(false, Ordering::Release);
                lock(&exchange.result)
                    .take()
                    .expect("a finished part leaves its result")
            }
        };
        SECOND_CORE.with(|c| c.borrow().as_ref().map(|core| core.out.set(false)));
        let ra = ra.unwrap_or_else(|payload| resume_unwind(payload));
        match rb {
            Ok(v) => (ra, *v.downcast::<RB>().expect("a part gives back its own type")),
            Err(payload) => resume_unwind(payload),
        }
    }

    /// The next chunk of `units` to take, from the count of units taken,
    /// `next`: a quarter of those left, at least one. Large chunks first
    /// keep the claims few; small ones last keep the core that ends first
    /// from waiting long for the other. This is guided self-scheduling
    /// (Polychronopoulos and Kuck 1987) with a chunk of R/(2P) for R units
    /// left on P = 2 cores, factoring's chunk size (Hummel, Schonberg and
    /// Flynn 1992), not guided self-scheduling's R/P: so the first chunk a
    /// slower core takes is a quarter of the work, not half.
    fn claim(next: &AtomicUsize, units: usize) -> Option<std::ops::Range<usize>> {
        let mut start = next.load(Ordering::Relaxed);
        loop {
            if start >= units {
                return None;
            }
            let end = start + ((units - start) / 4).max(1);
            match next.compare_exchange_weak(start, end, Ordering::Relaxed, Ordering::Relaxed) {
                Ok(_) => return Some(start..end),
                Err(now) => start = now,
            }
        }
    }

    /// `fill` of every unit of `out` (`out.len() / unit_len` units of
    /// `unit_len` values each), in chunks that this thread and the second
    /// core of [`with_second_core`] take in turn, each the next one not yet
    /// taken ([`claim`]): a core that is slower, or busy elsewhere, takes
    /// fewer. A half given to each core ([`join`]) waits for the slower of
    /// the two, and the two cores of this shared machine were measured to
    /// differ by up to 1.8× on the same half (docs/performance.md).
    /// `fill(units, values)` must compute each unit from its own values
    /// only; then the results are the same wherever each chunk runs.
    /// Without a second core, `fill(0..units, out)`.
    pub fn fill_in_turns<T, F>(out: &mut [T], unit_len: usize, fill: F)
    where
        T: Copy + Default + Send + 'static,
        F: Fn(std::ops::Range<usize>, &mut [T]) + Send + Sync + 'static,
    {
        debug_assert!(unit_len > 0, "a unit holds at least one value");
        let unit_len = unit_len.max(1);
        let units = out.len() / unit_len;
        if units < 2 || !has_second_core() {
            return fill(0..units, out);
        }
        let next = std::sync::Arc::new(AtomicUsize::new(0));
        let fill = std::sync::Arc::new(fill);
        let theirs = {
            let (next, fill) = (std::sync::Arc::clone(&next), std::sync::Arc::clone(&fill));
            move || {
                let mut done = Vec::new();
                while let Some(chunk) = claim(&next, units) {
                    let mut values = vec![T::default(); chunk.len() * unit_len];
                    fill(chunk.clone(), &mut values);
                    done.push((chunk, values));
                }
                done
            }
        };
        let ours = || {
            while let Some(chunk) = claim(&next, units) {
                let values = &mut out[chunk.start * unit_len..chunk.end * unit_len];
                fill(chunk, values);
            }
        };
        let ((), done) = join(ours, theirs);
        for (chunk, values) in done {
            out[chunk.start * unit_len..chunk.end * unit_len].copy_from_slice(&values);
        }
    }

    /// `f` of every item, in order, the items taken one at a time by this
    /// thread and the second core of [`with_second_core`], each the next
    /// one not yet taken (so give the costly ones first: the last to be
    /// taken are then the cheap ones; Graham 1969). Each result is `f` of
    /// its item alone. Without a second core, a plain map.
    pub fn map_in_turns<T, R, F>(items: Vec<T>, f: F) -> Vec<R>
    where
        T: Send + Sync + 'static,
        R: Send + 'static,
        F: Fn(&T) -> R + Send + Sync + 'static,
    {
        if items.len() < 2 || !has_second_core() {
            return items.iter().map(f).collect();
        }
        let n = items.len();
        let shared = std::sync::Arc::new((items, f, AtomicUsize::new(0)));
        let take = |(items, f, next): &(Vec<T>, F, AtomicUsize)| {
            let mut done = Vec::new();
            loop {
                let k = next.fetch_add(1, Ordering::Relaxed);
                if k >= items.len() {
                    return done;
                }
                done.push((k, f(&items[k])));
            }
        };
        let theirs = {
            let shared = std::sync::Arc::clone(&shared);
            move || take(&shared)
        };
        let (ours, theirs) = join(|| take(&shared), theirs);
        let mut slots: Vec<Option<R>> = (0..n).map(|_| None).collect();
        for (k, r) in ours.into_iter().chain(theirs) {
            slots[k] = Some(r);
        }
        slots
            .into_iter()
            .map(|r| r.expect("every item is taken once"))
            .collect()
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

/// `f()` run with a second core, for the tests of split work: retried
/// while another test's map holds the budget's helper (for up to 10 s).
/// None when the budget has one thread (`TEXROLL_THREADS=1`, one core).
#[cfg(all(test, not(target_arch = "wasm32")))]
pub(crate) fn with_second_core_for_test<R>(f: impl Fn() -> R) -> Option<R> {
    if thread_budget() < 2 {
        eprintln!("one thread in the budget: the split is not tested");
        return None;
    }
    for _ in 0..1000 {
        if let Some(r) = with_second_core(|| has_second_core().then(|| f_after_a_handshake(&f))) {
            return Some(r);
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    panic!("no second core for 10 s: the budget's helpers stay held");
}

/// `f()` once the helper has taken a part (it then waits busily for the
/// next), so that `f`'s short parts meet a helper that is running, not
/// one still being started.
#[cfg(all(test, not(target_arch = "wasm32")))]
fn f_after_a_handshake<R>(f: impl Fn() -> R) -> R {
    let taken = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let mark = std::sync::Arc::clone(&taken);
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(10);
    join(
        || {
            while !taken.load(std::sync::atomic::Ordering::SeqCst) && std::time::Instant::now() < deadline {
                std::hint::spin_loop();
            }
        },
        move || mark.store(true, std::sync::atomic::Ordering::SeqCst),
    );
    f()
}

/// No second core in WebAssembly: the split is not tested there.
#[cfg(all(test, target_arch = "wasm32"))]
pub(crate) fn with_second_core_for_test<R>(_f: impl Fn() -> R) -> Option<R> {
    None
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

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

    /// Joins on a second core give the sequential pairs, nested joins too,
    /// many in a row (each part taken by either thread).
    #[test]
    fn joins_are_the_sequential_pairs() {
        let data: std::sync::Arc<Vec<u64>> = std::sync::Arc::new((0..1000).collect());
        let pairs = |k: u64| {
            let theirs = std::sync::Arc::clone(&data);
            join(
                || data.iter().map(|v| v * k).sum::<u64>(),
                move || theirs.iter().map(|v| v + k).sum::<u64>(),
            )
        };
        let plain: Vec<(u64, u64)> = (0..500).map(|k| (499_500 * k, 499_500 + 1000 * k)).collect();
        assert_eq!(with_second_core(|| (0..500).map(pairs).collect::<Vec<_>>()), plain);
        assert_eq!((0..500).map(pairs).collect::<Vec<_>>(), plain);
        assert_eq!(with_second_core(|| join(|| join(|| 1, || 2), || 3)), ((1, 2), 3));
    }

    /// With a second core, a part that waits for its partner is taken by
    /// the helper (another thread), and gives the same result.
    #[test]
    fn the_second_core_takes_parts() {
        let (helped, elsewhere) = with_second_core(|| {
            let here = std::thread::current().id();
            let ((), there) = join(
                || std::thread::sleep(std::time::Duration::from_millis(20)),
                || std::thread::current().id(),
            );
            (has_second_core(), there != here)
        });
        // Another test's map may hold the budget's helper: then no claim.
        if helped {
            assert!(elsewhere, "the helper took no part in 20 ms");
        }
        assert!(!has_second_core(), "the helper ends with its closure");
    }

    /// Who did the parts of a test of work in turns: the count of units the
    /// second core took, and, once `slow` is set, this thread held back in
    /// each of its parts. It waits until the second core has taken one
    /// (or until a deadline), then sleeps 20 ms.
    struct Tally {
        main: std::thread::ThreadId,
        deadline: std::time::Instant,
        by_helper: AtomicUsize,
        slow: std::sync::atomic::AtomicBool,
    }

    impl Tally {
        fn new() -> std::sync::Arc<Tally> {
            std::sync::Arc::new(Tally {
                main: std::thread::current().id(),
                deadline: std::time::Instant::now() + std::time::Duration::from_secs(20),
                by_helper: AtomicUsize::new(0),
                slow: std::sync::atomic::AtomicBool::new(false),
            })
        }

        /// A part of `units` units, on whichever thread runs it.
        fn part(&self, units: usize) {
            if std::thread::current().id() != self.main {
                self.by_helper.fetch_add(units, Ordering::SeqCst);
            } else if self.slow.load(Ordering::SeqCst) {
                while self.by_helper.load(Ordering::SeqCst) == 0 && std::time::Instant::now() < self.deadline {
                    std::thread::yield_now();
                }
                std::thread::sleep(std::time::Duration::from_millis(20));
            }
        }

        /// From now on, counted afresh with this thread held back.
        fn slow_down(&self) {
            self.by_helper.store(0, Ordering::SeqCst);
            self.slow.store(true, Ordering::SeqCst);
        }

        fn by_helper(&self) -> usize {
            self.by_helper.load(Ordering::SeqCst)
        }
    }

    /// Filled in turns, every unit holds what `fill` alone gives it, to
    /// the bit, and a thread slowed down fills fewer units: with this one
    /// held back in each of its chunks ([`Tally`]), the second core fills
    /// more than half of the units.
    #[test]
    fn units_filled_in_turns_are_the_units_filled_alone() {
        let tally = Tally::new();
        let fill = {
            let tally = std::sync::Arc::clone(&tally);
            std::sync::Arc::new(move |units: std::ops::Range<usize>, out: &mut [f64]| {
                tally.part(units.len());
                for (u, pair) in units.zip(out.chunks_exact_mut(2)) {
                    pair[0] = (u as f64 * 0.37).sin() / 3.0;
                    pair[1] = pair[0].exp();
                }
            })
        };
        let call = |out: &mut [f64]| {
            let fill = std::sync::Arc::clone(&fill);
            fill_in_turns(out, 2, move |u, o| fill(u, o));
        };
        let mut alone = vec![0.0; 2 * 37];
        call(&mut alone);
        assert_eq!(tally.by_helper(), 0, "no second core, no helper");
        let split = with_second_core_for_test(|| {
            tally.slow_down();
            let mut out = vec![f64::NAN; 2 * 37];
            call(&mut out);
            out
        });
        if let Some(split) = split {
            let same = split.iter().zip(&alone).all(|(a, b)| a.to_bits() == b.to_bits());
            assert!(same, "{split:?} against {alone:?}");
            assert!(tally.by_helper() > 37 / 2, "{} of 37 units", tally.by_helper());
        }
    }

    /// Items mapped in turns give the plain map's results in order, and
    /// with this thread held back in each of its items ([`Tally`]), the
    /// second core maps more than half of them.
    #[test]
    fn items_mapped_in_turns_are_the_map_in_order() {
        let tally = Tally::new();
        let f = {
            let tally = std::sync::Arc::clone(&tally);
            move |&i: &u64| {
                tally.part(1);
                i * i + 7
            }
        };
        let items: Vec<u64> = (0..12).collect();
        let plain: Vec<u64> = items.iter().map(|i| i * i + 7).collect();
        assert_eq!(map_in_turns(items.clone(), f.clone()), plain);
        let mapped = with_second_core_for_test(|| {
            tally.slow_down();
            map_in_turns(items.clone(), f.clone())
        });
        if let Some(mapped) = mapped {
            assert_eq!(mapped, plain);
            assert!(tally.by_helper() > items.len() / 2, "{} of 12", tally.by_helper());
        }
    }

    /// Within a join's own part there is no second core to split for
    /// (a join there runs its parts in turn, and says so), and after the
    /// join there is again; a `with_second_core` inside the part leaves
    /// the outer one as it was.
    #[test]
    fn a_joins_own_part_has_no_second_core() {
        let seen = with_second_core_for_test(|| {
            let ((inside, nested), ()) = join(|| (has_second_core(), with_second_core(|| join(|| 1, || 2))), || ());
            (inside, nested, has_second_core())
        });
        if let Some((inside, nested, after)) = seen {
            assert_eq!((inside, nested, after), (false, (1, 2), true));
        }
    }

    /// A panic in the part on the second core is raised by its join, with
    /// its own message, and the run goes on after it.
    #[test]
    fn a_part_that_panics_panics_its_join() {
        let r = std::panic::catch_unwind(|| with_second_core(|| join(|| 1, || -> i32 { panic!("the second part") })));
        let payload = r.expect_err("the join panics");
        assert_eq!(payload.downcast_ref::<&str>(), Some(&"the second part"));
        assert_eq!(with_second_core(|| join(|| 4, || 5)), (4, 5));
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
