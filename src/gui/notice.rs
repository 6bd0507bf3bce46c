//! A message for the user in the top bar, and whether it reports a failure: the kind is said
//! where the message is made, never guessed afterwards from its words.

/// Whether a [`Notice`] reports something done or something that failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NoticeKind {
    /// Something was done ("opened ...", "written to ...").
    Info,
    /// Something was refused or failed; shown in the theme's error colour.
    Error,
}

/// A message for the user.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Notice {
    text: String,
    kind: NoticeKind,
}

impl Notice {
    /// A notice that something was done.
    pub fn info(text: impl Into<String>) -> Self {
        Self {
            text: text.into(),
            kind: NoticeKind::Info,
        }
    }

    /// A notice that something was refused or failed.
    pub fn error(text: impl Into<String>) -> Self {
        Self {
            text: text.into(),
            kind: NoticeKind::Error,
        }
    }

    /// What it says.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// What kind of notice it is.
    pub fn kind(&self) -> NoticeKind {
        self.kind
    }
}
