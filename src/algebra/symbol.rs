//! Named symbols, interned so that comparing two is comparing two integers.
//! A symbol's name is LaTeX as the paper writes it (`P_{3}`, `\Omega`,
//! `\ddot{x}`), so printing needs no table.

use std::collections::HashMap;
use std::fmt;
use std::sync::{Mutex, OnceLock};

/// An interned symbol.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Sym(u32);

struct Interner {
    names: Vec<String>,
    ids: HashMap<String, u32>,
}

fn interner() -> &'static Mutex<Interner> {
    static I: OnceLock<Mutex<Interner>> = OnceLock::new();
    I.get_or_init(|| {
        Mutex::new(Interner {
            names: Vec::new(),
            ids: HashMap::new(),
        })
    })
}

impl Sym {
    /// The symbol with this name (LaTeX), created on first use.
    pub fn new(name: &str) -> Sym {
        let mut i = interner().lock().expect("symbol table");
        if let Some(&id) = i.ids.get(name) {
            return Sym(id);
        }
        let id = i.names.len() as u32;
        i.names.push(name.to_string());
        i.ids.insert(name.to_string(), id);
        Sym(id)
    }

    /// `base_{index}`, e.g. `P_{3}`.
    pub fn indexed(base: &str, index: i64) -> Sym {
        Sym::new(&format!("{base}_{{{index}}}"))
    }

    /// The name.
    pub fn name(self) -> String {
        interner().lock().expect("symbol table").names[self.0 as usize].clone()
    }

    /// The base of an indexed name (`P` for `P_{3}`), or the whole name.
    pub fn base(self) -> String {
        let n = self.name();
        match n.find("_{") {
            Some(i) => n[..i].to_string(),
            None => n,
        }
    }
}

impl fmt::Display for Sym {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name())
    }
}
