//! Keeps Mesa's Vulkan device-select layer from printing a stray error on headless machines.
//!
//! Mesa installs an implicit Vulkan layer (`VK_LAYER_MESA_device_select`) that, when
//! any Vulkan instance is created, asks Wayland for the default display to pick a
//! GPU. On a server, a container or a CI runner there is no `XDG_RUNTIME_DIR`, and
//! libwayland then prints `error: XDG_RUNTIME_DIR is invalid or not set in the
//! environment.` to stderr, twice, before every render: a line that reads as mien's
//! failure although the render succeeds. mien picks its adapter itself, so the
//! layer's choice is not needed; `NODEVICE_SELECT=1` is Mesa's own switch to skip it.

/// Mesa's switch that disables its device-select layer.
const SWITCH: &str = "NODEVICE_SELECT";

/// Sets `NODEVICE_SELECT=1` when there is no Wayland runtime folder and the user has
/// not set the switch either way.
///
/// Must be called at the start of `main`, before any thread is started.
pub(crate) fn apply() {
    if wants_switch(
        std::env::var_os("XDG_RUNTIME_DIR").as_deref(),
        std::env::var_os(SWITCH).is_some(),
    ) {
        // SAFETY: called first thing in `main`, while the process has one thread,
        // so nothing reads the environment concurrently.
        unsafe { std::env::set_var(SWITCH, "1") };
    }
}

/// Whether the switch is wanted: no (or an empty) runtime folder, and no switch set.
fn wants_switch(runtime_dir: Option<&std::ffi::OsStr>, switch_set: bool) -> bool {
    !switch_set && runtime_dir.is_none_or(|d| d.is_empty())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::OsStr;

    #[test]
    fn only_without_a_runtime_folder_and_never_over_the_users_choice() {
        assert!(wants_switch(None, false));
        assert!(wants_switch(Some(OsStr::new("")), false));
        assert!(!wants_switch(Some(OsStr::new("/run/user/1000")), false));
        assert!(!wants_switch(None, true));
    }
}
