//! An allocator that passes every call on to the system allocator and tells a hook
//! about each allocation, so a test binary can count them its own way.

use std::alloc::{GlobalAlloc, Layout, System};

/// The system allocator, calling `note` before every allocation (not deallocation).
///
/// `note` must not allocate: it runs inside the allocator.
pub struct Counting {
    /// Called once per allocation, zeroed allocation or reallocation.
    pub note: fn(),
}

// SAFETY: every call is passed on to `System` unchanged; `note` must not allocate.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        (self.note)();
        // SAFETY: the caller's contract is passed on.
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        (self.note)();
        // SAFETY: the caller's contract is passed on.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        (self.note)();
        // SAFETY: the caller's contract is passed on.
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract is passed on.
        unsafe { System.dealloc(ptr, layout) }
    }
}
