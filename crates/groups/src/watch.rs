//! A process-wide watch over the long exact computations of this crate (the decomposition of a
//! large network: its symmetry group, character table and one projector per isotypic
//! component). Between steps they call the installed hook with the name of the step they start;
//! the hook may stop them (a time budget), and they then return [`GroupError::Stopped`] naming
//! the step. The hook never changes a result that is returned: it only decides whether there is
//! one.

use std::sync::RwLock;

use super::GroupError;

/// Called with the name of the step about to start; `true` stops the computation.
pub type Hook = fn(&str) -> bool;

static HOOK: RwLock<Option<Hook>> = RwLock::new(None);

/// Installs `hook` for the whole process (`None`: no watch, the default).
pub fn set_hook(hook: Option<Hook>) {
    if let Ok(mut h) = HOOK.write() {
        *h = hook;
    }
}

/// `Ok` to go on with the step named by `stage` (named only when a hook is installed);
/// `Err(GroupError::Stopped)` naming it when the hook says stop.
pub fn step(stage: impl FnOnce() -> String) -> Result<(), GroupError> {
    let hook = HOOK.read().ok().and_then(|h| *h);
    let Some(h) = hook else {
        return Ok(());
    };
    let s = stage();
    match h(&s) {
        true => Err(GroupError::Stopped(s)),
        false => Ok(()),
    }
}
