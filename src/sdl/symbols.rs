//! POV-Ray's symbol tables: one global table, and one more for each include file being
//! read and each macro being run. `#local` declares in the innermost table; `#declare`
//! changes a name wherever it is visible, or declares it globally when it is new
//! (POV-Ray's `Parse_Declare`). Entries are shared cells, so that a macro parameter given
//! a bare identifier refers to the caller's variable, as in POV-Ray.

use std::cell::RefCell;
use std::rc::Rc;

use rustc_hash::FxHashMap as HashMap;

use super::token::Span;
use super::value::Value;

/// A declared name: its value and where it was last declared.
#[derive(Debug, Clone)]
pub struct Symbol {
    /// The value.
    pub value: Value,
    /// The `#declare` (or parameter) that gave it.
    pub declared_at: Span,
}

/// A shared symbol cell.
pub type SymbolRef = Rc<RefCell<Symbol>>;

/// The stack of tables; the first is the global one.
#[derive(Debug)]
pub struct SymbolTables {
    tables: Vec<HashMap<String, SymbolRef>>,
    /// Every name a macro was ever declared under: the token layer asks of each
    /// identifier whether it calls a macro, and most are not in here.
    macro_names: rustc_hash::FxHashSet<String>,
}

impl Default for SymbolTables {
    fn default() -> Self {
        SymbolTables {
            tables: vec![HashMap::default()],
            macro_names: Default::default(),
        }
    }
}

impl SymbolTables {
    /// The innermost visible entry of `name`.
    pub fn lookup(&self, name: &str) -> Option<&SymbolRef> {
        self.tables.iter().rev().find_map(|t| t.get(name))
    }

    /// Whether `name` may name a macro (false: it certainly does not).
    #[inline]
    pub fn may_be_macro(&self, name: &str) -> bool {
        !self.macro_names.is_empty() && self.macro_names.contains(name)
    }

    /// Whether `name` is declared in any visible table.
    pub fn contains(&self, name: &str) -> bool {
        self.lookup(name).is_some()
    }

    /// `#declare name = value`: updates the visible entry, or adds a global one.
    pub fn declare(&mut self, name: &str, value: Value, at: Span) {
        if let Some(e) = self.lookup(name) {
            *e.borrow_mut() = Symbol {
                value,
                declared_at: at,
            };
            return;
        }
        self.tables[0].insert(name.to_string(), cell(value, at));
    }

    /// Declares `name` in the global table whatever is visible (macros are global).
    pub fn declare_global(&mut self, name: &str, value: Value, at: Span) {
        if matches!(value, Value::Macro(_)) {
            self.macro_names.insert(name.to_string());
        }
        self.tables[0].insert(name.to_string(), cell(value, at));
    }

    /// `#local name = value`: updates the entry of the innermost table, or adds one there.
    pub fn local(&mut self, name: &str, value: Value, at: Span) {
        self.local_in(self.depth(), name, value, at);
    }

    /// `#local` into the table that was innermost when there were `depth` tables: a
    /// declaration whose value ended a macro body (its `#end` read while looking for an
    /// optional `;`) goes to the macro's table, which is gone, and so is dropped.
    pub fn local_in(&mut self, depth: usize, name: &str, value: Value, at: Span) {
        if depth == 0 || depth > self.tables.len() {
            return;
        }
        let top = &mut self.tables[depth - 1];
        match top.get(name) {
            Some(e) => {
                *e.borrow_mut() = Symbol {
                    value,
                    declared_at: at,
                };
            }
            None => {
                top.insert(name.to_string(), cell(value, at));
            }
        }
    }

    /// Binds `name` in the innermost table to an existing cell (a by-reference parameter).
    pub fn bind(&mut self, name: &str, entry: SymbolRef) {
        self.tables
            .last_mut()
            .expect("global table")
            .insert(name.to_string(), entry);
    }

    /// `#undef name`: removes the innermost entry; false when there was none.
    pub fn undef(&mut self, name: &str) -> bool {
        self.tables
            .iter_mut()
            .rev()
            .find_map(|t| t.remove(name))
            .is_some()
    }

    /// Opens a table (an include file or a macro call begins).
    pub fn push(&mut self) {
        self.tables.push(HashMap::default());
    }

    /// Closes the innermost table; the global one stays.
    pub fn pop(&mut self) {
        if self.tables.len() > 1 {
            self.tables.pop();
        }
    }

    /// Number of open tables (1: the global one alone).
    pub fn depth(&self) -> usize {
        self.tables.len()
    }
}

/// A new cell.
pub fn cell(value: Value, at: Span) -> SymbolRef {
    Rc::new(RefCell::new(Symbol {
        value,
        declared_at: at,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declare_updates_a_visible_local_and_local_shadows() {
        let mut s = SymbolTables::default();
        s.declare("A", Value::float(1.0), Span::default());
        s.push();
        s.local("A", Value::float(2.0), Span::default());
        s.declare("A", Value::float(3.0), Span::default());
        assert_eq!(s.lookup("A").unwrap().borrow().value, Value::float(3.0));
        s.pop();
        assert_eq!(s.lookup("A").unwrap().borrow().value, Value::float(1.0));
        s.push();
        s.declare("B", Value::float(4.0), Span::default());
        s.pop();
        assert!(s.contains("B"), "a new #declare is global");
    }

    #[test]
    fn bound_parameters_share_the_callers_cell() {
        let mut s = SymbolTables::default();
        s.declare("X", Value::float(1.0), Span::default());
        let e = s.lookup("X").unwrap().clone();
        s.push();
        s.bind("P", e);
        s.declare("P", Value::float(5.0), Span::default());
        s.pop();
        assert_eq!(s.lookup("X").unwrap().borrow().value, Value::float(5.0));
    }
}
