//! The wasm32 build's allocator: power-of-two size classes with a free list
//! each, carved from `memory.grow`. A few hundred bytes of wasm instead of
//! dlmalloc's 7 KB.
//!
//! It can be this simple because the simulation allocates only when it is
//! configured: constructors, `copy()`, `setParams` (a handful of changes),
//! error messages and the strings and arrays wasm-bindgen passes; stepping
//! allocates nothing (`tests/no_alloc.rs`). So a block is never split or
//! merged: it is rounded up to a power of two (at least 8 bytes and its
//! alignment), freed blocks go onto their size's list, and an allocation
//! takes the first block of its size's list or else a new one from the top
//! of the heap. Memory is then bounded by the most that was live at once,
//! size by size: creating and freeing widgets over and over reuses the same
//! blocks (tests/js/memory.test.mjs checks 2 000 cycles leave memory flat).
//!
//! Every block of size `2^c` is aligned to `2^c` (to 64 KiB beyond that), so
//! any alignment up to its size is met; the space skipped to align a new
//! block is itself cut into aligned blocks for the smaller lists. Blocks of
//! 64 KiB and more are whole pages of their own. wasm32 without threads is
//! single-threaded, so the state needs no lock.

use std::alloc::{GlobalAlloc, Layout};
use std::arch::wasm32;
use std::cell::UnsafeCell;

#[cfg(target_feature = "atomics")]
compile_error!("src/alloc.rs is single-threaded: build without the atomics target feature");

const PAGE: usize = 65_536;
/// Size classes `2^0 ..= 2^31` (the smallest used is `2^3`).
const CLASSES: usize = 32;

struct State {
    /// The first free block of each class; each free block holds the next.
    free: [*mut u8; CLASSES],
    /// The unused part of the last pages grown: `[top, end)`.
    top: usize,
    end: usize,
}

pub struct Pow2Heap(UnsafeCell<State>);

// Single-threaded (see the module docs and the compile_error above).
unsafe impl Sync for Pow2Heap {}

impl Pow2Heap {
    pub const fn new() -> Pow2Heap {
        Pow2Heap(UnsafeCell::new(State { free: [std::ptr::null_mut(); CLASSES], top: 0, end: 0 }))
    }
}

impl Default for Pow2Heap {
    fn default() -> Self {
        Pow2Heap::new()
    }
}

/// The class of a layout: the `c` with `2^c ≥ max(size, align, 8)`, or
/// `None` beyond `2^31`.
fn class(layout: Layout) -> Option<usize> {
    let size = layout.size().max(layout.align()).max(8);
    let c = (usize::BITS - (size - 1).leading_zeros()) as usize;
    (c < CLASSES).then_some(c)
}

impl State {
    /// Pushes a block of class `c` onto its list.
    unsafe fn push(&mut self, c: usize, block: *mut u8) {
        // (c < CLASSES always: `%` spares a bounds check.)
        unsafe { (block as *mut *mut u8).write(self.free[c % CLASSES]) };
        self.free[c % CLASSES] = block;
    }

    /// A new block of class `c`, from the top of the heap or new pages.
    unsafe fn fresh(&mut self, c: usize) -> *mut u8 {
        let size = 1usize << c;
        if size >= PAGE {
            return grow(size / PAGE);
        }
        loop {
            // Align the top to the block's size, giving the gap to smaller lists.
            while self.top % size != 0 && self.top < self.end {
                let piece = 1usize << self.top.trailing_zeros();
                unsafe { self.push(piece.trailing_zeros() as usize, self.top as *mut u8) };
                self.top += piece;
            }
            if self.top < self.end && self.end - self.top >= size {
                let block = self.top as *mut u8;
                self.top += size;
                return block;
            }
            // Out of room: the rest of these pages goes to the smaller lists
            // as above, then one new page (sizes here are below a page).
            while self.top < self.end {
                let piece = (1usize << self.top.trailing_zeros()).min(self.end - self.top);
                let piece = 1usize << (usize::BITS - 1 - piece.leading_zeros());
                if piece >= 8 {
                    unsafe { self.push(piece.trailing_zeros() as usize, self.top as *mut u8) };
                }
                self.top += piece;
            }
            let page = grow(1);
            if page.is_null() {
                return page;
            }
            (self.top, self.end) = (page as usize, page as usize + PAGE);
        }
    }
}

/// `pages` new pages of wasm memory, or null.
fn grow(pages: usize) -> *mut u8 {
    let old = wasm32::memory_grow(0, pages);
    if old == usize::MAX {
        std::ptr::null_mut()
    } else {
        (old * PAGE) as *mut u8
    }
}

unsafe impl GlobalAlloc for Pow2Heap {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let Some(c) = class(layout) else { return std::ptr::null_mut() };
        if layout.align() > PAGE {
            return std::ptr::null_mut();
        }
        // SAFETY: single-threaded, and nothing here re-enters the allocator.
        let state = unsafe { &mut *self.0.get() };
        let block = state.free[c % CLASSES];
        if block.is_null() {
            unsafe { state.fresh(c) }
        } else {
            state.free[c % CLASSES] = unsafe { (block as *mut *mut u8).read() };
            block
        }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        if let Some(c) = class(layout) {
            unsafe { (*self.0.get()).push(c, ptr) };
        }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: the caller's contract for realloc makes this a valid layout.
        let new = unsafe { Layout::from_size_align_unchecked(new_size, layout.align()) };
        if class(new) == class(layout) {
            return ptr; // the block already has room
        }
        let fresh = unsafe { self.alloc(new) };
        if !fresh.is_null() {
            unsafe {
                std::ptr::copy_nonoverlapping(ptr, fresh, layout.size().min(new_size));
                self.dealloc(ptr, layout);
            }
        }
        fresh
    }
}
