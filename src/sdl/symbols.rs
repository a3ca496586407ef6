//! POV-Ray's symbol tables: one global table, and one more for each include file being
//! read and each macro being run. `#local` declares in the innermost table; `#declare`
//! changes a name wherever it is visible, or declares it globally when it is new
//! (POV-Ray's `Parse_Declare`). Entries are shared cells, so that a macro parameter given
//! a bare identifier refers to the caller's variable, as in POV-Ray.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::Arc;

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

/// One table: names (shared with the macro definitions whose parameters they are) to
/// cells.
type Table = HashMap<Arc<str>, SymbolRef>;

/// The stack of tables; the first is the global one.
#[derive(Debug)]
pub struct SymbolTables {
    tables: Vec<Table>,
    /// Tables closed, emptied and kept for the next include file or macro call, so that
    /// a macro called in a loop does not allocate one each time.
    spare: Vec<Table>,
    /// Every name a macro was ever declared under: the token layer asks of each
    /// identifier whether it calls a macro, and most are not in here.
    macro_names: rustc_hash::FxHashSet<String>,
    /// Bit `n` (`n` < 63) or 63 (longer) is set when a macro name has `n` bytes: a cheap
    /// first test of [`SymbolTables::may_be_macro`].
    macro_lengths: u64,
    /// Bit `c` is set when a macro name starts with byte `c` (names are ASCII).
    macro_initials: u128,
}

impl Default for SymbolTables {
    fn default() -> Self {
        SymbolTables {
            tables: vec![HashMap::default()],
            spare: Vec::new(),
            macro_names: Default::default(),
            macro_lengths: 0,
            macro_initials: 0,
        }
    }
}

/// The bit of [`SymbolTables::macro_lengths`] for a name of `len` bytes.
#[inline]
fn length_bit(len: usize) -> u64 {
    1 << len.min(63)
}

/// The bit of [`SymbolTables::macro_initials`] for a name starting with byte `c`.
#[inline]
fn initial_bit(c: u8) -> u128 {
    1 << (c & 127)
}

impl SymbolTables {
    /// The innermost visible entry of `name`.
    #[inline]
    pub fn lookup(&self, name: &str) -> Option<&SymbolRef> {
        // Empty tables (an include file or a macro without locals) are passed over
        // without hashing the name for them.
        self.tables
            .iter()
            .rev()
            .filter(|t| !t.is_empty())
            .find_map(|t| t.get(name))
    }

    /// Whether `name` may name a macro (false: it certainly does not).
    #[inline]
    pub fn may_be_macro(&self, name: &str) -> bool {
        self.macro_lengths & length_bit(name.len()) != 0
            && name
                .as_bytes()
                .first()
                .is_some_and(|&c| self.macro_initials & initial_bit(c) != 0)
            && self.macro_names.contains(name)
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
        self.tables[0].insert(name.into(), cell(value, at));
    }

    /// Declares `name` in the global table whatever is visible (macros are global).
    pub fn declare_global(&mut self, name: &str, value: Value, at: Span) {
        if matches!(value, Value::Macro(_)) {
            self.macro_names.insert(name.to_string());
            self.macro_lengths |= length_bit(name.len());
            if let Some(&c) = name.as_bytes().first() {
                self.macro_initials |= initial_bit(c);
            }
        }
        self.tables[0].insert(name.into(), cell(value, at));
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
                top.insert(name.into(), cell(value, at));
            }
        }
    }

    /// Binds `name` in the innermost table to an existing cell (a by-reference parameter).
    pub fn bind(&mut self, name: &Arc<str>, entry: SymbolRef) {
        self.tables
            .last_mut()
            .expect("global table")
            .insert(name.clone(), entry);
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
        let table = self.spare.pop().unwrap_or_default();
        self.tables.push(table);
    }

    /// Closes the innermost table; the global one stays.
    pub fn pop(&mut self) {
        if self.tables.len() > 1
            && let Some(mut table) = self.tables.pop()
        {
            table.clear();
            if self.spare.len() < SPARE_TABLES {
                self.spare.push(table);
            }
        }
    }

    /// Number of open tables (1: the global one alone).
    pub fn depth(&self) -> usize {
        self.tables.len()
    }
}

/// Most emptied tables kept for reuse.
const SPARE_TABLES: usize = 64;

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
        s.bind(&"P".into(), e);
        s.declare("P", Value::float(5.0), Span::default());
        s.pop();
        assert_eq!(s.lookup("X").unwrap().borrow().value, Value::float(5.0));
    }
}
