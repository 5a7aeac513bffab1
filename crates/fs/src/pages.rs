//! Large buffers backed by 2 MiB pages where the kernel allows it. Filling fresh memory costs a
//! page fault per 4 KiB page — on a virtual machine several microseconds each, a large share
//! of `footing eval`'s CPU time on MOT17 (docs/benchmarks.md). Linux's
//! transparent huge pages in `madvise` mode (Debian's default) serve 2 MiB per fault to the
//! ranges a process marks.

/// Ask for huge pages under the 2 MiB-aligned part of `len` bytes from `ptr`, before they are
/// first written. Only a hint: the contents and their meaning are unchanged, and where the
/// kernel has no huge page to give it falls back to small ones.
fn prefer_huge_pages(ptr: *const u8, len: usize) {
    #[cfg(target_os = "linux")]
    {
        const HUGE: usize = 2 << 20;
        let start = (ptr as usize).next_multiple_of(HUGE);
        let end = (ptr as usize + len) / HUGE * HUGE;
        if end > start {
            // SAFETY: madvise with MADV_HUGEPAGE changes how pages of this mapping are backed,
            // never their contents; the range lies inside memory this process owns.
            unsafe {
                libc::madvise(start as *mut libc::c_void, end - start, libc::MADV_HUGEPAGE);
            }
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = (ptr, len);
}

/// `v`'s spare capacity marked for huge pages ([`prefer_huge_pages`]).
pub fn prefer_huge_pages_for<T>(v: &mut Vec<T>) {
    let spare = v.spare_capacity_mut();
    prefer_huge_pages(spare.as_ptr().cast(), std::mem::size_of_val(spare));
}
