//! Runs a third-party parser so that a panic inside it becomes an error
//! value and prints nothing: the binary must report bad input in one line,
//! and the default panic hook would add a backtrace banner.

use std::cell::Cell;
use std::panic::{self, AssertUnwindSafe};
use std::sync::Once;

thread_local! {
    static SILENCED: Cell<bool> = const { Cell::new(false) };
}

static INSTALL: Once = Once::new();

/// `f()`, or the panic's message. Panics elsewhere (other threads, or this
/// thread outside `f`) still reach the previous hook unchanged.
pub(super) fn catch<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    INSTALL.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            if !SILENCED.with(Cell::get) {
                previous(info);
            }
        }));
    });
    let was = SILENCED.with(|s| s.replace(true));
    // The parser's state is dropped with the panic; nothing of it is reused.
    let result = panic::catch_unwind(AssertUnwindSafe(f));
    SILENCED.with(|s| s.set(was));
    result.map_err(|payload| {
        let message = payload
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_default();
        if message.is_empty() {
            "the parser failed on this input".into()
        } else {
            format!("the parser failed on this input: {message}")
        }
    })
}

#[cfg(test)]
mod tests {
    use super::catch;

    #[test]
    fn a_panic_becomes_its_message() {
        let r: Result<(), String> = catch(|| panic!("index 7 out of range"));
        assert!(r.unwrap_err().contains("index 7 out of range"));
        assert_eq!(catch(|| 3), Ok(3));
    }
}
