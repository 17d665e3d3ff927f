//! What the fmi2 and fmi3 adapters share at the C boundary: panics caught and turned into
//! errors, C strings and arrays read safely, the resource location URI decoded.

use std::ffi::{CStr, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use crate::problem::Problem;

/// Runs `f`, turning a panic into an error: no panic crosses the C boundary.
pub fn guarded<T>(f: impl FnOnce() -> Result<T, Problem>) -> Result<T, Problem> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(result) => result,
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            Err(Problem::error(format!("internal error (panic caught at the FMI boundary): {what}")))
        }
    }
}

/// A C string argument as UTF-8; `what` names the argument in the error.
///
/// # Safety
/// `p` is null or points to a NUL-terminated string.
pub unsafe fn text<'a>(p: *const c_char, what: &str) -> Result<&'a str, Problem> {
    if p.is_null() {
        return Err(Problem::error(format!("{what}: null string")));
    }
    // SAFETY: non-null and NUL-terminated per the caller's contract.
    unsafe { CStr::from_ptr(p) }.to_str().map_err(|_| Problem::error(format!("{what}: not UTF-8")))
}

/// A C array argument of `n` elements; null is accepted only for `n == 0`.
///
/// # Safety
/// `p` is null or points to `n` valid elements.
pub unsafe fn array<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Problem> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(Problem::error(format!("{what}: null array of {n} elements")));
    }
    // SAFETY: non-null and `n` elements per the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable C array argument of `n` elements; null is accepted only for `n == 0`.
///
/// # Safety
/// `p` is null or points to `n` valid, writable elements not otherwise borrowed.
pub unsafe fn array_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Problem> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(Problem::error(format!("{what}: null array of {n} elements")));
    }
    // SAFETY: non-null, `n` writable elements per the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// The folder of an FMI resource location: a `file:` URI (percent-decoded) or a plain path;
/// `None` for anything else or an empty location.
pub fn resource_folder(location: &str) -> Option<PathBuf> {
    let path = match location.strip_prefix("file:") {
        Some(rest) => {
            let rest = rest.strip_prefix("//localhost").or_else(|| rest.strip_prefix("//")).unwrap_or(rest);
            percent_decode(rest)?
        }
        None if !location.is_empty() => location.to_string(),
        None => return None,
    };
    Some(PathBuf::from(path))
}

fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_locations_decode_to_paths() {
        assert_eq!(resource_folder("file:///tmp/a%20b/resources"), Some(PathBuf::from("/tmp/a b/resources")));
        assert_eq!(resource_folder("file://localhost/tmp/r"), Some(PathBuf::from("/tmp/r")));
        assert_eq!(resource_folder("file:/tmp/r/"), Some(PathBuf::from("/tmp/r/")));
        assert_eq!(resource_folder("/tmp/r"), Some(PathBuf::from("/tmp/r")));
        assert_eq!(resource_folder(""), None);
        assert_eq!(resource_folder("file:///bad%zz"), None);
    }

    #[test]
    fn a_panic_becomes_an_error() {
        let r: Result<(), Problem> = guarded(|| panic!("boom"));
        assert!(r.unwrap_err().message.contains("boom"));
    }
}
