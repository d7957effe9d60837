//! Logging through the importer's callback, by log category.
//!
//! Messages with a status worse than OK (warnings, discards, errors) always reach the importer:
//! they explain a refused call. Debug messages (status OK) pass only in the categories switched
//! on by `loggingOn` at instantiation or by `fmi2SetDebugLogging`.

use super::Status;

/// Categories every model of this project declares, with their descriptions.
pub const GENERIC_CATEGORIES: &[(&str, &str)] = &[
    (
        "logEvents",
        "Discrete events: device engagement and release, stick and slip",
    ),
    (
        "logStatusWarning",
        "Messages of calls that return fmi2Warning",
    ),
    (
        "logStatusDiscard",
        "Messages of calls that return fmi2Discard",
    ),
    ("logStatusError", "Messages of calls that return fmi2Error"),
    ("logStatusFatal", "Messages of calls that return fmi2Fatal"),
    ("logCalls", "Every FMI function call with its arguments"),
];

/// Where messages go: the importer's callback, wrapped by the ABI layer in a safe closure.
pub type Sink = Box<dyn Fn(Status, &str, &str) + Send>;

/// One instance's logger.
pub struct Logger {
    sink: Option<Sink>,
    categories: Vec<&'static str>,
    enabled: Vec<bool>,
}

impl std::fmt::Debug for Logger {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Logger")
            .field("categories", &self.categories)
            .field("enabled", &self.enabled)
            .finish()
    }
}

impl Logger {
    /// `categories`: all categories the model declares; `logging_on` switches all of them on.
    pub fn new(sink: Option<Sink>, categories: Vec<&'static str>, logging_on: bool) -> Self {
        let enabled = vec![logging_on; categories.len()];
        Logger {
            sink,
            categories,
            enabled,
        }
    }

    /// A logger that drops everything (tests, benchmarks).
    pub fn silent() -> Self {
        Logger::new(None, Vec::new(), false)
    }

    /// `fmi2SetDebugLogging`: with no categories named, all are switched; naming an unknown
    /// category is an error that says which ones exist.
    pub fn set_debug_logging(&mut self, on: bool, names: &[&str]) -> Result<(), String> {
        if names.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = on);
            return Ok(());
        }
        for name in names {
            match self.categories.iter().position(|c| c == name) {
                Some(i) => self.enabled[i] = on,
                None => {
                    return Err(format!(
                        "unknown log category '{name}'; this FMU declares: {}",
                        self.categories.join(", ")
                    ));
                }
            }
        }
        Ok(())
    }

    /// Whether debug messages of `category` pass (to skip formatting them when they don't).
    pub fn enabled(&self, category: &str) -> bool {
        self.sink.is_some()
            && self
                .categories
                .iter()
                .zip(&self.enabled)
                .any(|(c, on)| *on && *c == category)
    }

    /// A debug message in `category`, if that category is on.
    pub fn debug(&self, category: &str, message: &str) {
        if self.enabled(category) {
            self.emit(Status::Ok, category, message);
        }
    }

    /// A message explaining a non-OK status: always passed on.
    pub fn status(&self, status: Status, message: &str) {
        let category = match status {
            Status::Ok | Status::Pending => "logAll",
            Status::Warning => "logStatusWarning",
            Status::Discard => "logStatusDiscard",
            Status::Error => "logStatusError",
            Status::Fatal => "logStatusFatal",
        };
        self.emit(status, category, message);
    }

    fn emit(&self, status: Status, category: &str, message: &str) {
        if let Some(sink) = &self.sink {
            sink(status, category, message);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Mutex};

    fn capture() -> (Logger, Arc<Mutex<Vec<String>>>) {
        let lines = Arc::new(Mutex::new(Vec::new()));
        let l2 = lines.clone();
        let sink: Sink = Box::new(move |s, c, m| l2.lock().unwrap().push(format!("{s:?} {c} {m}")));
        let cats = GENERIC_CATEGORIES.iter().map(|(c, _)| *c).collect();
        (Logger::new(Some(sink), cats, false), lines)
    }

    #[test]
    fn debug_messages_follow_the_categories_errors_always_pass() {
        let (mut log, lines) = capture();
        log.debug("logEvents", "hidden");
        log.status(Status::Error, "shown");
        log.set_debug_logging(true, &["logEvents"]).unwrap();
        log.debug("logEvents", "now shown");
        log.debug("logCalls", "still hidden");
        let got = lines.lock().unwrap().clone();
        assert_eq!(
            got,
            vec!["Error logStatusError shown", "Ok logEvents now shown"]
        );
        let e = log.set_debug_logging(true, &["nope"]).unwrap_err();
        assert!(e.contains("logEvents"), "{e}");
    }
}
