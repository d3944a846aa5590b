//! Reading mien's RON files: one parser setup and one way of reporting its errors.
//!
//! Every reader parses through [`parse`], so every file accepts the same RON
//! (implicit `Some`, nesting bounded by ron's recursion limit) and every fault
//! is a [`LocatedError`] in mien's words: no Rust type names, control
//! characters escaped and echoed tokens cut short.

use ron::Error as RonError;
use serde::de::DeserializeOwned;

use crate::LocatedError;
use crate::limits::MAX_NESTING;
use crate::quote::{escape_control, quote_token};

/// Parses `text` as RON into `T`; `source_name` names the file in errors.
///
/// Validation done inside `T`'s deserialization (custom errors) is reported at
/// the value at fault, like syntax errors.
pub fn parse<T: DeserializeOwned>(source_name: &str, text: &str) -> Result<T, LocatedError> {
    ron::Options::default()
        .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
        .with_recursion_limit(MAX_NESTING)
        .from_str::<T>(text)
        .map_err(|e| {
            LocatedError::new(
                source_name,
                e.span.start.line,
                e.span.start.col,
                &describe(&e.code),
            )
        })
}

/// A ron error in mien's words.
fn describe(code: &RonError) -> String {
    match code {
        RonError::Message(m) | RonError::Io(m) => escape_control(m),
        RonError::Eof => "unexpected end of file".to_owned(),
        RonError::ExpectedDifferentStructName { found, .. } => format!(
            "unexpected name `{}` before `(`: write the value without a name",
            quote_token(found)
        ),
        RonError::ExpectedNamedStructLike(_) | RonError::ExpectedStructName(_) => {
            "expected opening `(`".to_owned()
        }
        RonError::InvalidValueForType { expected, found } => format!(
            "expected {} but found {}",
            plain_expected(expected),
            plain_found(found)
        ),
        RonError::ExpectedDifferentLength { expected, found } => format!(
            "expected {} but found {} element{}",
            plain_expected(expected),
            found,
            if *found == 1 { "" } else { "s" }
        ),
        RonError::NoSuchEnumVariant {
            expected, found, ..
        } => format!(
            "unknown value `{}`, {}",
            quote_token(found),
            one_of(expected, "values")
        ),
        RonError::NoSuchStructField {
            expected, found, ..
        } => format!(
            "unknown field `{}`, {}",
            quote_token(found),
            one_of(expected, "fields")
        ),
        RonError::MissingStructField { field, .. } => format!("missing field `{field}`"),
        RonError::DuplicateStructField { field, .. } => format!("duplicate field `{field}`"),
        RonError::UnexpectedChar(c) => {
            format!("unexpected character `{}`", escape_control(&c.to_string()))
        }
        RonError::InvalidIdentifier(s) | RonError::SuggestRawIdentifier(s) => {
            format!("invalid identifier `{}`", quote_token(s))
        }
        RonError::NoSuchExtension(s) => format!("unknown RON extension `{}`", quote_token(s)),
        RonError::ExceededRecursionLimit => {
            format!("nested more than {MAX_NESTING} levels deep")
        }
        RonError::UnclosedLineComment | RonError::UnclosedBlockComment => {
            "unclosed comment".to_owned()
        }
        RonError::ExpectedRawValue => "expected a value".to_owned(),
        RonError::Utf8Error(_) => "invalid UTF-8".to_owned(),
        RonError::InvalidIntegerDigit { digit, base } => format!(
            "invalid digit `{}` for a base-{base} integer",
            escape_control(&digit.to_string())
        ),
        // The rest carry no input and no type names: ron's own words, in lower case.
        other => lower_first(&escape_control(&other.to_string())),
    }
}

/// `text` with its first letter in lower case, as mien's messages begin.
fn lower_first(text: &str) -> String {
    let mut chars = text.chars();
    match chars.next() {
        Some(first) => first.to_lowercase().chain(chars).collect(),
        None => String::new(),
    }
}

/// `expected, found …` for a list of the names a file may write.
fn one_of(names: &[&str], none: &str) -> String {
    match names {
        [] => format!("there are no {none}"),
        [one] => format!("expected `{one}`"),
        [rest @ .., last] => {
            let rest: Vec<String> = rest.iter().map(|n| format!("`{n}`")).collect();
            format!("expected one of {} or `{last}`", rest.join(", "))
        }
    }
}

/// What serde says was expected, with Rust's type names put in a file's terms.
fn plain_expected(expected: &str) -> String {
    let primitive = match expected {
        "f32" | "f64" => Some("a number"),
        "u8" | "u16" | "u32" | "u64" | "u128" | "usize" | "i8" | "i16" | "i32" | "i64" | "i128"
        | "isize" => Some("an integer"),
        "option" => Some("an optional value"),
        "char" => Some("a character"),
        "unit" => Some("`()`"),
        "variant identifier" => Some("a value name"),
        "field identifier" => Some("a field name"),
        _ => None,
    };
    if let Some(p) = primitive {
        return p.to_owned();
    }
    let words: Vec<&str> = expected.split(' ').collect();
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < words.len() {
        let w = words[i];
        let next = words.get(i + 1).copied();
        // serde's derives say "struct Name", "tuple struct Name", "unit struct Name",
        // "newtype struct Name", "struct variant Enum::Name", "enum Name".
        let skip = match (w, next) {
            ("tuple" | "unit" | "newtype", Some("struct")) => Some((3, "a `( … )` value")),
            ("struct" | "tuple", Some("variant")) => Some((3, "a `( … )` value")),
            ("struct", Some(_)) => Some((2, "a `( … )` value")),
            ("enum", Some(_)) => Some((2, "a value name")),
            _ => None,
        };
        match skip {
            Some((n, plain)) => {
                out.push(plain.to_owned());
                i += n;
            }
            None => {
                out.push(escape_control(w));
                i += 1;
            }
        }
    }
    out.join(" ")
}

/// What serde says was found, with a quoted string cut short.
fn plain_found(found: &str) -> String {
    match found.strip_prefix("the string ") {
        Some(quoted) => {
            let inner = quoted
                .strip_prefix('"')
                .and_then(|q| q.strip_suffix('"'))
                .unwrap_or(quoted);
            format!("the string `{}`", quote_token(inner))
        }
        None => escape_control(found),
    }
}

#[cfg(test)]
mod tests;
