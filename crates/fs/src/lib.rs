//! File-system helpers every layer of Footing shares, and nothing else: atomic writes, the
//! limits on what a file may ask for, huge pages for big buffers, the cache folder.

pub mod atomic;
pub mod limits;
pub mod pages;
pub mod paths;
