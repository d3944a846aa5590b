//! Target-name keys: the spelling-independent form under which a rig map's target
//! names and a face's target names meet.
//!
//! A key is case-insensitive and ignores separators; a side suffix in any of the
//! usual styles (`Left`, `_L`, `_l`, `.L`, `-left`, or a bare capital `L` after a
//! lower-case letter) becomes `left`, and likewise for the right. So `eyeBlinkLeft`,
//! `eyeBlink_L`, `EyeBlink_L`, `eye_blink_left` and `eyeBlinkL` share one key. A
//! name-space before the last `.` (`blendShape1.jawOpen`) is dropped, and so are a
//! leading index (`A25_Jaw_Open`, as Reallusion numbers the ARKit set) and the
//! prefixes a rig map lists (`viseme_`).

/// The key of a target name, after dropping any of `prefixes` (case-insensitively).
pub fn key(name: &str, prefixes: &[String]) -> String {
    let mut name = name.trim();
    if let Some((space, last)) = name.rsplit_once('.')
        && !space.is_empty()
        && !is_side_word(last)
        && !last.is_empty()
    {
        name = last;
    }
    name = without_index(name);
    for prefix in prefixes {
        if name.len() > prefix.len()
            && let Some(head) = name.get(..prefix.len())
            && head.eq_ignore_ascii_case(prefix)
        {
            name = &name[prefix.len()..];
            break;
        }
    }
    let (stem, side) = split_side(name);
    let mut key: String = stem
        .chars()
        .filter(|c| c.is_alphanumeric())
        .flat_map(char::to_lowercase)
        .collect();
    key.push_str(side);
    key
}

/// `name` without a leading index of one letter, two digits and an underscore, as
/// Reallusion numbers the ARKit set on Character Creator and ActorCore heads
/// (`A25_Jaw_Open`, `A38_Mouth_Smile_Left`).
fn without_index(name: &str) -> &str {
    match name.as_bytes() {
        [l, d1, d2, b'_', _, ..]
            if l.is_ascii_alphabetic() && d1.is_ascii_digit() && d2.is_ascii_digit() =>
        {
            &name[4..]
        }
        _ => name,
    }
}

/// Whether `word` is a side on its own (`l`, `r`, `left`, `right`, any case).
fn is_side_word(word: &str) -> bool {
    ["l", "r", "left", "right"]
        .iter()
        .any(|s| word.eq_ignore_ascii_case(s))
}

/// Splits a side suffix off `name`: the stem and `left`, `right` or nothing.
fn split_side(name: &str) -> (&str, &'static str) {
    let lower = name.to_ascii_lowercase();
    for (word, side) in [("left", "left"), ("right", "right")] {
        if lower.len() > word.len()
            && lower.ends_with(word)
            && name.is_char_boundary(name.len() - word.len())
        {
            return (&name[..name.len() - word.len()], side);
        }
    }
    let bytes = name.as_bytes();
    if bytes.len() >= 2 {
        let last = bytes[bytes.len() - 1];
        let before = bytes[bytes.len() - 2];
        let side = match last {
            b'L' | b'l' => "left",
            b'R' | b'r' => "right",
            _ => return (name, ""),
        };
        let separated = matches!(before, b'_' | b'.' | b'-' | b' ');
        let bare_capital = last.is_ascii_uppercase() && before.is_ascii_lowercase();
        if separated || bare_capital {
            return (&name[..name.len() - 1], side);
        }
    }
    (name, "")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn k(name: &str) -> String {
        key(name, &["viseme_".to_owned()])
    }

    #[test]
    fn side_styles_share_a_key() {
        for name in [
            "eyeBlinkLeft",
            "eyeBlink_L",
            "EyeBlink_L",
            "eye_blink_left",
            "eyeBlinkL",
            "EYEBLINK.l",
            "eyeBlink-Left",
        ] {
            assert_eq!(k(name), "eyeblinkleft", "{name}");
        }
        assert_eq!(k("mouthSmile_R"), "mouthsmileright");
        assert_eq!(k("blendShape1.mouthSmileRight"), "mouthsmileright");
    }

    #[test]
    fn words_that_end_in_l_or_r_keep_them() {
        assert_eq!(k("mouthRollUpper"), "mouthrollupper");
        assert_eq!(k("mouthShrugLower"), "mouthshruglower");
        assert_eq!(k("jawForward"), "jawforward");
        assert_eq!(k("cheekPuff"), "cheekpuff");
        assert_eq!(k("RR"), "rr");
        assert_eq!(k("L"), "l");
    }

    #[test]
    fn reallusion_indices_drop() {
        assert_eq!(k("A25_Jaw_Open"), "jawopen");
        assert_eq!(k("A38_Mouth_Smile_Left"), "mouthsmileleft");
        assert_eq!(k("A01_Brow_Inner_Up"), "browinnerup");
        assert_eq!(k("A33_Mouth_Roll_Upper"), "mouthrollupper");
        // Not an index: other shapes of letters and digits, or nothing after it.
        assert_eq!(k("AB1_Jaw"), "ab1jaw");
        assert_eq!(k("A5_Jaw"), "a5jaw");
        assert_eq!(k("A25_"), "a25");
        assert_eq!(k("Key 12"), "key12");
    }

    #[test]
    fn viseme_prefixes_drop_in_any_case() {
        assert_eq!(k("viseme_aa"), "aa");
        assert_eq!(k("VISEME_PP"), "pp");
        assert_eq!(k("viseme_I"), "i");
        assert_eq!(k("viseme_"), "viseme");
        assert_eq!(key("viseme_aa", &[]), "visemeaa");
    }
}
