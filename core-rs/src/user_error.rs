//! The one error type for problems with user data: a sentence that names
//! keyframes by placeholder, and those keyframes.
//!
//! Keyframes are numbered in time order. The message ([`std::fmt::Display`])
//! numbers them from 1, as the core's messages always have; an editor that
//! labels keyframes differently (A, B, C…) fills the same template with its
//! labels ([`UserError::fill`]), so the wording exists once, here.

/// A problem with user data, naming the keyframes that cause it.
#[derive(Clone, Debug, PartialEq)]
pub struct UserError {
    /// The sentence, with `{0}`, `{1}`, … where the keyframes of [`Self::keys`] go.
    template: String,
    /// The keyframes named, 0-based indices in time order.
    keys: Vec<usize>,
}

impl UserError {
    /// A message about no keyframe in particular.
    #[must_use]
    pub fn new(message: impl Into<String>) -> Self {
        Self { template: message.into(), keys: Vec::new() }
    }

    /// A message naming `keys` (0-based) at the placeholders `{0}`, `{1}`, … of `template`.
    #[must_use]
    pub fn about(keys: &[usize], template: impl Into<String>) -> Self {
        let template = template.into();
        debug_assert!((0..keys.len()).all(|i| template.contains(&format!("{{{i}}}"))), "template {template:?} lacks a placeholder");
        Self { template, keys: keys.to_vec() }
    }

    /// The template, with `{0}`, `{1}`, … for the keyframes.
    #[must_use]
    pub fn template(&self) -> &str {
        &self.template
    }

    /// The keyframes named, 0-based indices in time order.
    #[must_use]
    pub fn keys(&self) -> &[usize] {
        &self.keys
    }

    /// The message with each keyframe written as `label(index)`.
    #[must_use]
    pub fn fill(&self, label: impl Fn(usize) -> String) -> String {
        self.keys
            .iter()
            .enumerate()
            .fold(self.template.clone(), |text, (i, &key)| text.replace(&format!("{{{i}}}"), &label(key)))
    }
}

impl std::fmt::Display for UserError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.fill(|i| (i + 1).to_string()))
    }
}

impl std::error::Error for UserError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_from_one_or_fills_labels() {
        let e = UserError::about(&[2, 3], "keyframes {0} and {1} are too close");
        assert_eq!(e.to_string(), "keyframes 3 and 4 are too close");
        assert_eq!(e.fill(|i| char::from(b'A' + i as u8).to_string()), "keyframes C and D are too close");
        assert_eq!(e.keys(), &[2, 3]);
        assert_eq!(UserError::new("no keyframes").to_string(), "no keyframes");
    }
}
