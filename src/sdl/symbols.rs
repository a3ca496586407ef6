//! POV-Ray's symbol tables: one global table, and one more for each include file being
//! read and each macro being run. `#local` declares in the innermost table; `#declare`
//! changes a name wherever it is visible, or declares it globally when it is new
//! (POV-Ray's `Parse_Declare`). Entries are shared cells, so that a macro parameter given
//! a bare identifier refers to the caller's variable, as in POV-Ray.
//!
//! Names are interned: each has a number ([`Sym`]), and each number one stack of the
//! entries visible under it, innermost last, so that a look-up is an index and not a
//! walk over the tables. The keywords are interned first, in the keyword table's order,
//! so that whether a word is a keyword is known from its number too. A word read from a
//! scene text is found again through a small cache keyed by where its bytes are.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use rustc_hash::FxHashMap as HashMap;
use smallvec::SmallVec;

use super::keywords::{KEYWORDS, Keyword};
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

/// The number of an interned name.
pub type Sym = u32;

/// Slots of the interner's cache (a power of two).
const CACHE_SLOTS: usize = 4096;

/// Names and their numbers.
struct Interner {
    by_name: HashMap<Rc<str>, Sym>,
    names: Vec<Rc<str>>,
    /// By the address of a name's bytes: that address, the name's length and its
    /// number. Only names inside a text registered as lasting ([`Interner::lasting`]) are
    /// put here, so that an address and a length always mean the same bytes.
    cache: Box<[Cell<(usize, usize, Sym)>]>,
    /// The texts (start address, length) whose bytes stay put while the tables live:
    /// the scene's sources.
    lasting: Vec<(usize, usize)>,
}

impl Interner {
    fn new() -> Self {
        let mut i = Interner {
            by_name: HashMap::default(),
            names: Vec::with_capacity(KEYWORDS.len() + 64),
            cache: (0..CACHE_SLOTS)
                .map(|_| Cell::new((0, 0, 0)))
                .collect::<Vec<_>>()
                .into_boxed_slice(),
            lasting: Vec::new(),
        };
        for k in KEYWORDS {
            i.intern(k.word);
        }
        debug_assert_eq!(i.names.len(), KEYWORDS.len(), "a keyword listed twice");
        i
    }

    #[inline]
    fn slot(&self, name: &str) -> &Cell<(usize, usize, Sym)> {
        let p = name.as_ptr() as usize;
        &self.cache[(p ^ (p >> 11)) & (CACHE_SLOTS - 1)]
    }

    /// The number of `name`, if it has one.
    #[inline]
    fn find(&self, name: &str) -> Option<Sym> {
        let (p, len, s) = self.slot(name).get();
        if p == name.as_ptr() as usize && len == name.len() {
            return Some(s);
        }
        self.find_slow(name)
    }

    #[inline(never)]
    fn find_slow(&self, name: &str) -> Option<Sym> {
        let s = *self.by_name.get(name)?;
        self.remember(name, s);
        Some(s)
    }

    /// Puts `name` in the cache if its bytes are in a lasting text.
    fn remember(&self, name: &str, s: Sym) {
        let p = name.as_ptr() as usize;
        if self
            .lasting
            .iter()
            .any(|&(start, len)| p >= start && p + name.len() <= start + len)
        {
            self.slot(name).set((p, name.len(), s));
        }
    }

    /// The number of `name`, given one if it has none yet.
    fn intern(&mut self, name: &str) -> Sym {
        if let Some(s) = self.find(name) {
            return s;
        }
        let s = self.names.len() as Sym;
        let rc: Rc<str> = name.into();
        self.names.push(rc.clone());
        self.by_name.insert(rc, s);
        self.remember(name, s);
        s
    }
}

/// One visible entry of a name: the table it is in (0: the global one) and its cell.
#[derive(Debug, Clone)]
struct Entry {
    table: u32,
    cell: SymbolRef,
}

/// The stack of tables; the first is the global one.
pub struct SymbolTables {
    names: Interner,
    /// By name number: the entries visible under it, by table, innermost last.
    entries: Vec<SmallVec<[Entry; 1]>>,
    /// By open table: the names declared in it (a name can be listed twice).
    tables: Vec<Vec<Sym>>,
    /// Name lists of closed tables, kept for the next include file or macro call, so
    /// that a macro called in a loop does not allocate one each time.
    spare: Vec<Vec<Sym>>,
    /// By name number: whether a macro was ever declared under the name (the token layer
    /// asks of each identifier whether it calls a macro).
    macro_names: Vec<bool>,
    /// Bit `n` (`n` < 63) or 63 (longer) is set when a macro name has `n` bytes: a cheap
    /// first test of [`SymbolTables::may_be_macro`].
    macro_lengths: u64,
    /// Bit `c` is set when a macro name starts with byte `c` (names are ASCII).
    macro_initials: u128,
    /// Cells of closed tables that nothing else refers to, kept for new entries, so that
    /// the locals and parameters of a macro called in a loop are not allocated each time.
    spare_cells: Vec<SymbolRef>,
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

impl std::fmt::Debug for SymbolTables {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SymbolTables")
            .field("tables", &self.tables.len())
            .finish_non_exhaustive()
    }
}

impl Default for SymbolTables {
    fn default() -> Self {
        SymbolTables {
            names: Interner::new(),
            entries: Vec::new(),
            tables: vec![Vec::new()],
            spare: Vec::new(),
            macro_names: Vec::new(),
            macro_lengths: 0,
            macro_initials: 0,
            spare_cells: Vec::new(),
        }
    }
}

impl SymbolTables {
    /// Registers `text` as one whose bytes stay where they are for as long as these
    /// tables live (a source text of the scene), so that names read from it are found
    /// by their address.
    pub fn lasting_text(&mut self, text: &str) {
        self.names
            .lasting
            .push((text.as_ptr() as usize, text.len()));
    }

    /// The keyword `word` is, if it is one (found by its number).
    #[inline]
    pub fn keyword(&self, word: &str) -> Option<&'static Keyword> {
        let s = self.names.find(word)? as usize;
        KEYWORDS.get(s)
    }

    /// The innermost visible entry of `name`.
    #[inline]
    pub fn lookup(&self, name: &str) -> Option<&SymbolRef> {
        let s = self.names.find(name)? as usize;
        self.entries.get(s)?.last().map(|e| &e.cell)
    }

    /// Whether `name` may name a macro (false: it certainly does not).
    #[inline]
    pub fn may_be_macro(&self, name: &str) -> bool {
        self.macro_lengths & length_bit(name.len()) != 0
            && name
                .as_bytes()
                .first()
                .is_some_and(|&c| self.macro_initials & initial_bit(c) != 0)
            && self.may_be_macro_slow(name)
    }

    #[inline(never)]
    fn may_be_macro_slow(&self, name: &str) -> bool {
        self.names
            .find(name)
            .is_some_and(|s| self.macro_names.get(s as usize).copied().unwrap_or(false))
    }

    /// Whether `name` is declared in any visible table.
    pub fn contains(&self, name: &str) -> bool {
        self.lookup(name).is_some()
    }

    /// The number of `name`, given one if it has none yet.
    pub fn intern(&mut self, name: &str) -> Sym {
        self.names.intern(name)
    }

    /// The entry stack of name number `s`, made if new.
    fn stack_of(&mut self, s: Sym) -> (Sym, &mut SmallVec<[Entry; 1]>) {
        if self.entries.len() <= s as usize {
            self.entries.resize_with(s as usize + 1, SmallVec::new);
        }
        (s, &mut self.entries[s as usize])
    }

    /// Puts `cell` in table `table` under `name`, replacing the entry the name has there.
    fn set_in(&mut self, table: usize, name: &str, cell: SymbolRef) {
        let s = self.names.intern(name);
        self.set_sym_in(table, s, cell);
    }

    /// [`SymbolTables::set_in`] for name number `s`.
    fn set_sym_in(&mut self, table: usize, s: Sym, cell: SymbolRef) {
        let (s, stack) = self.stack_of(s);
        let t = table as u32;
        // Entries are kept in table order: the place of table `t` is after every
        // entry of an outer table (most often at the end).
        if stack.last().is_none_or(|e| e.table < t) {
            stack.push(Entry { table: t, cell });
            self.tables[table].push(s);
            return;
        }
        let at = stack.iter().rposition(|e| e.table <= t);
        match at {
            Some(i) if stack[i].table == t => stack[i].cell = cell,
            _ => {
                let i = at.map_or(0, |i| i + 1);
                stack.insert(i, Entry { table: t, cell });
                self.tables[table].push(s);
            }
        }
    }

    /// `#declare name = value`: updates the visible entry, or adds a global one.
    pub fn declare(&mut self, name: &str, value: Value, at: Span) {
        if let Some(e) = self.lookup(name) {
            set_cell(e, value, at);
            return;
        }
        let c = self.new_cell(value, at);
        self.set_in(0, name, c);
    }

    /// Declares `name` in the global table whatever is visible (macros are global).
    pub fn declare_global(&mut self, name: &str, value: Value, at: Span) {
        if matches!(value, Value::Macro(_)) {
            let s = self.names.intern(name) as usize;
            if self.macro_names.len() <= s {
                self.macro_names.resize(s + 1, false);
            }
            self.macro_names[s] = true;
            self.macro_lengths |= length_bit(name.len());
            if let Some(&c) = name.as_bytes().first() {
                self.macro_initials |= initial_bit(c);
            }
        }
        let c = self.new_cell(value, at);
        self.set_in(0, name, c);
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
        let table = depth - 1;
        let s = self.names.intern(name);
        if let Some(e) = self
            .entries
            .get(s as usize)
            .and_then(|st| st.iter().rfind(|e| e.table as usize == table))
        {
            set_cell(&e.cell, value, at);
            return;
        }
        let c = self.new_cell(value, at);
        self.set_sym_in(table, s, c);
    }

    /// Binds name number `s` (from [`SymbolTables::intern`]) in the innermost table to an
    /// existing cell (a by-reference parameter).
    pub fn bind_sym(&mut self, s: Sym, entry: SymbolRef) {
        self.set_sym_in(self.tables.len() - 1, s, entry);
    }

    /// `#undef name`: removes the innermost entry; false when there was none.
    pub fn undef(&mut self, name: &str) -> bool {
        let Some(s) = self.names.find(name) else {
            return false;
        };
        self.entries
            .get_mut(s as usize)
            .and_then(|st| st.pop())
            .is_some()
    }

    /// Opens a table (an include file or a macro call begins).
    pub fn push(&mut self) {
        let table = self.spare.pop().unwrap_or_default();
        self.tables.push(table);
    }

    /// Closes the innermost table; the global one stays.
    pub fn pop(&mut self) {
        if self.tables.len() <= 1 {
            return;
        }
        let t = (self.tables.len() - 1) as u32;
        let mut names = self.tables.pop().expect("open");
        for &s in &names {
            let stack = &mut self.entries[s as usize];
            if stack.last().is_some_and(|e| e.table == t)
                && let Some(e) = stack.pop()
                && Rc::strong_count(&e.cell) == 1
                && Rc::weak_count(&e.cell) == 0
                && self.spare_cells.len() < SPARE_CELLS
            {
                // The value goes now, as it would with the cell.
                let mut c = e.cell.borrow_mut();
                if !matches!(c.value, Value::Num(_)) {
                    c.value = Value::float(0.0);
                }
                drop(c);
                self.spare_cells.push(e.cell);
            }
        }
        names.clear();
        if self.spare.len() < SPARE_TABLES {
            self.spare.push(names);
        }
    }

    /// A new cell holding `value` (one of the spare cells when there is one).
    pub fn new_cell(&mut self, value: Value, at: Span) -> SymbolRef {
        match self.spare_cells.pop() {
            Some(c) => {
                set_cell(&c, value, at);
                c
            }
            None => cell(value, at),
        }
    }

    /// Number of open tables (1: the global one alone).
    pub fn depth(&self) -> usize {
        self.tables.len()
    }
}

/// Most emptied tables kept for reuse.
const SPARE_TABLES: usize = 64;

/// Most spare cells kept for reuse.
const SPARE_CELLS: usize = 256;

/// Gives the cell `c` the value `value` declared at `at`.
#[inline]
pub fn set_cell(c: &SymbolRef, value: Value, at: Span) {
    *c.borrow_mut() = Symbol {
        value,
        declared_at: at,
    };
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
    fn keywords_are_known_by_their_number() {
        let s = SymbolTables::default();
        assert_eq!(s.keyword("sphere").map(|k| k.word), Some("sphere"));
        assert_eq!(s.keyword("while").map(|k| k.word), Some("while"));
        assert!(s.keyword("Sphere").is_none());
        let owned = String::from("declare");
        assert_eq!(s.keyword(&owned).map(|k| k.word), Some("declare"));
    }

    #[test]
    fn undef_and_tables_closing_leave_outer_entries() {
        let mut s = SymbolTables::default();
        s.declare("X", Value::float(1.0), Span::default());
        s.push();
        s.local("X", Value::float(2.0), Span::default());
        assert!(s.undef("X"));
        s.local("X", Value::float(3.0), Span::default());
        s.push();
        s.local_in(1, "Y", Value::float(4.0), Span::default());
        assert_eq!(s.lookup("X").unwrap().borrow().value, Value::float(3.0));
        s.pop();
        s.pop();
        assert_eq!(s.lookup("X").unwrap().borrow().value, Value::float(1.0));
        assert_eq!(s.lookup("Y").unwrap().borrow().value, Value::float(4.0));
    }

    #[test]
    fn bound_parameters_share_the_callers_cell() {
        let mut s = SymbolTables::default();
        s.declare("X", Value::float(1.0), Span::default());
        let e = s.lookup("X").unwrap().clone();
        s.push();
        let p = s.intern("P");
        s.bind_sym(p, e);
        s.declare("P", Value::float(5.0), Span::default());
        s.pop();
        assert_eq!(s.lookup("X").unwrap().borrow().value, Value::float(5.0));
    }
}
