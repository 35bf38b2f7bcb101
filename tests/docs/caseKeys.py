#!/usr/bin/env python3
# -----------------------------------------------------------------------------
# emParticleFoam: the keys and names the code accepts, read from its sources,
# against doc/case-reference.md, so that the reference cannot go stale.
# Copyright (C) 2026 emParticleFoam authors. GPL-3.0-or-later.
#
#   python3 tests/docs/caseKeys.py [root]          run the checks
#   python3 tests/docs/caseKeys.py [root] --list   print what was extracted
#
# What the code accepts (src/ and applications/, comments removed):
#   - every checkKeys(dict, LIST) call: LIST a brace list of string literals
#     (one line or many, bare or as wordList({...})), a wordList variable of
#     the same file (its definition and every .append of it, followed
#     through other variables), a function without arguments, Class::f() or
#     f() (the string literals of its body but those it compares with, and
#     the keys of the functions it calls, less those it skips with !=), or
#     Base::dictionaryConstructorTablePtr_->sortedToc() (the selection names
#     of Base's table). A LIST of any other form is itself a failure: the
#     check cannot tell what it accepts;
#   - every runtime-selection name: TypeName("name") of each class that
#     addToRunTimeSelectionTable(Base, Class, ...) registers;
#   - every Enum<...> name table, every wordList of string literals only
#     that a value is looked up in (.found) and every {"name", Kind::value}
#     table of src/ (the values a key such
#     as 'flow', 'scheme', 'interpolation', 'type', a friction 'model', a
#     drag 'law' or a near-field 'basis' takes);
#   - the system/controlDict keys the solver reads itself (a string literal
#     in a statement on ...controlDict(), or on a dictionary bound to it,
#     or read from a dictionary of an IFstream of a fileName built with
#     "controlDict": the file read before Time exists);
#   - emFDScheme's input keys (in.<getter>("key", ...), onOff(in, "key"),
#     and the {"key", Kind::value} tables it looks keys up through).
#
# How doc/case-reference.md is read: a section runs from a markdown heading
# to the next. A section documents the sources that its line
#     Read by: `path` [, `path` ...]
# names (a path, as from the repository's root). Its keys are the rows of
# its tables whose first cell is a backticked word (| `key` | ...); a first
# cell `<...>` (a name the user chooses, such as a patch's) is not a key.
#
# Checks (one count each), each failure a line starting with FAIL:
#   - each checkKeys call: each of its keys is a key row of a section whose
#     Read by names its file;
#   - each selection table and Enum table: each of its names appears,
#     backticked, in a section whose Read by names the file that defines
#     the name (the class's .H or .C, the Enum's file);
#   - the controlDict keys and emFDScheme's keys: likewise;
#   - each section: each of its key rows is a key that one of the files of
#     its Read by accepts (so the reference names no key that nothing reads),
#     and each file of its Read by exists.
# The last line is "docs: N passed, M failed".
# -----------------------------------------------------------------------------

import os
import re
import sys

REFERENCE = "doc/case-reference.md"


def after_quoted(text, i):
    """The index one past the string or character literal opening at i"""
    j = i + 1
    while j < len(text) and text[j] != text[i]:
        j += 2 if text[j] == "\\" else 1
    return j + 1


def strip_comments(text):
    """The text with // and /* */ comments blanked (newlines kept, so that
    line numbers hold) and string literals left as they are"""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c in "\"'":
            j = after_quoted(text, i)
            out.append(text[i:j])
            i = j
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch for ch in text[i:j] if ch == "\n"))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def balanced(text, start):
    """The end (one past) of the bracket group opening at text[start]"""
    pairs = {"(": ")", "{": "}", "[": "]"}
    stack = []
    i = start
    while i < len(text):
        c = text[i]
        if c in "\"'":
            i = after_quoted(text, i)
            continue
        if c in pairs:
            stack.append(pairs[c])
        elif c in ")}]":
            if not stack or stack.pop() != c:
                return -1
            if not stack:
                return i + 1
        i += 1
    return -1


def split_args(text):
    """Top-level comma-separated arguments of an argument list text"""
    args, depth, cur, i = [], 0, [], 0
    while i < len(text):
        c = text[i]
        if c in "\"'":
            j = after_quoted(text, i)
            cur.append(text[i:j])
            i = j
            continue
        if c in "({[":
            depth += 1
        elif c in ")}]":
            depth -= 1
        if c == "," and depth == 0:
            args.append("".join(cur).strip())
            cur = []
        else:
            cur.append(c)
        i += 1
    if "".join(cur).strip():
        args.append("".join(cur).strip())
    return args


STRING = re.compile(r'"((?:[^"\\]|\\.)*)"')


def literals(text):
    return STRING.findall(text)


def line_of(text, pos):
    return text.count("\n", 0, pos) + 1


class Sources:
    """The C++ sources of src/ and applications/, comments removed"""

    def __init__(self, root):
        self.root = root
        self.files = {}
        for top in ("src", "applications"):
            for d, dirs, names in os.walk(os.path.join(root, top)):
                dirs.sort()
                if "lnInclude" in d.split(os.sep):
                    continue
                for name in sorted(names):
                    if name.endswith((".C", ".H", ".cpp", ".hpp")):
                        path = os.path.join(d, name)
                        rel = os.path.relpath(path, root)
                        with open(path, encoding="utf-8",
                                  errors="replace") as f:
                            self.files[rel] = strip_comments(f.read())
        self.problems = []

    # -- selection tables ----------------------------------------------------

    def type_names(self):
        """{class: (name, file)} from TypeName("...") after class/struct"""
        names = {}
        decl = re.compile(r'\b(?:class|struct)\s+(\w+)\b[^;{]*\{')
        for rel, text in self.files.items():
            for m in decl.finditer(text):
                end = balanced(text, m.end() - 1)
                body = text[m.end():end if end > 0 else len(text)]
                # The TypeName of this class, not of a nested one
                t = re.search(r'\bTypeName\s*\(\s*"(\w+)"\s*\)', body)
                if t and m.group(1) not in names:
                    names[m.group(1)] = (t.group(1), rel)
        return names

    def selection_tables(self):
        """{base: [(name, class, files)]} of addToRunTimeSelectionTable"""
        typenames = self.type_names()
        tables = {}
        reg = re.compile(
            r'\baddToRunTimeSelectionTable\s*\(\s*(\w+)\s*,\s*(\w+)\s*,')
        for rel, text in self.files.items():
            for m in reg.finditer(text):
                base, cls = m.group(1), m.group(2)
                if cls not in typenames:
                    self.problems.append(
                        "%s:%d: addToRunTimeSelectionTable(%s, %s, ...): no "
                        "TypeName(\"...\") found for class %s"
                        % (rel, line_of(text, m.start()), base, cls, cls))
                    continue
                name, hfile = typenames[cls]
                tables.setdefault(base, []).append(
                    (name, cls, sorted({rel, hfile}), rel,
                     line_of(text, m.start())))
        return tables

    def enum_tables(self):
        """[(file, line, variable, [names])] of Enum<...> definitions"""
        out = []
        pat = re.compile(r'\bEnum\s*<[^;{()]*?>\s*(?:\n\s*)?([\w:]+)\s*\(')
        for rel, text in self.files.items():
            for m in pat.finditer(text):
                end = balanced(text, m.end() - 1)
                if end < 0:
                    continue
                body = text[m.end() - 1:end]
                names = literals(body)
                if names:
                    out.append((rel, line_of(text, m.start()),
                                m.group(1).split("::")[-1], names))
        return out

    def name_lists(self):
        """[(file, line, variable, [names])] of wordList variables defined
        by a list of string literals only that a value is looked up in
        (NAME.found(...)): the valid values of a key"""
        out = []
        pat = re.compile(r'\bwordList\s+(\w+)\s*([\(\{])')
        for rel, text in self.files.items():
            if rel.endswith("checkedRead.H"):
                continue        # the reader's own yes/no words
            for m in pat.finditer(text):
                end = balanced(text, m.end() - 1)
                inner = text[m.end():end - 1].strip()
                if inner.startswith("(") and inner.endswith(")"):
                    inner = inner[1:-1].strip()
                if not (inner.startswith("{") and inner.endswith("}")):
                    continue
                if STRING.sub("", inner[1:-1]).replace(",", "").strip():
                    continue
                # only a list that input is checked against
                if not re.search(r'\b%s\s*\.\s*(?:found|contains)\s*\('
                                 % m.group(1), text):
                    continue
                out.append((rel, line_of(text, m.start()), m.group(1),
                            literals(inner)))
        return out

    def pair_tables(self):
        """[(file, line, 'table', [names])] of {"name", Kind::value} tables
        of src/ (the kernels' name lookups, e.g. drag laws, near-field
        bases); emFDScheme's are its keys (fd_keys)"""
        out = []
        pat = re.compile(r'\{\s*"(\w+)"\s*,\s*[\w:]+::\w+\s*\}')
        for rel, text in self.files.items():
            if not rel.startswith("src/"):
                continue
            found = list(pat.finditer(text))
            if found:
                out.append((rel, line_of(text, found[0].start()),
                            "name table", [m.group(1) for m in found]))
        return out

    # -- checkKeys -------------------------------------------------------------

    def function_body(self, cls, name, rel):
        """The body of the function cls::name() (cls None: a free function,
        looked up in file rel first), or None"""
        order = [rel] + [f for f in self.files if f != rel]
        for f in order:
            text = self.files[f]
            if cls:
                for m in re.finditer(r'\b(?:class|struct)\s+%s\b[^;{]*\{'
                                     % cls, text):
                    cend = balanced(text, m.end() - 1)
                    body = text[m.end():cend]
                    k = re.search(r'\b%s\s*\(\s*\)\s*(?:const\s*)?\{'
                                  % name, body)
                    if k:
                        return body[k.end():balanced(body, k.end() - 1) - 1]
                pat = r'\b%s::%s\s*\(\s*\)\s*(?:const\s*)?\{' % (cls, name)
            else:
                pat = r'(?<![\w:.>])(?:Foam::)?%s\s*\(\s*\)\s*(?:const\s*)?\{' \
                    % name
            m = re.search(pat, text)
            if m:
                return text[m.end():balanced(text, m.end() - 1) - 1]
        return None

    def function_keys(self, cls, name, rel, tables, seen):
        """The keys a function returns: the string literals of its body but
        those it compares with (== or !=), and the keys of the functions it
        calls without arguments (X::keys()), less the literals it excludes
        with != (a loop that skips some of another list's keys)"""
        body = self.function_body(cls, name, rel)
        if body is None:
            return None
        compared = re.compile(r'[!=]=\s*"(?:[^"\\]|\\.)*"|'
                              r'"(?:[^"\\]|\\.)*"\s*[!=]=')
        excluded = set(re.findall(r'!=\s*"(\w+)"', body)) | \
            set(re.findall(r'"(\w+)"\s*!=', body))
        keys = literals(compared.sub("", body))
        for c in re.finditer(r'(?<![\w.>])(?:Foam::)?(?:(\w+)::)?(\w+)'
                             r'\s*\(\s*\)', body):
            key = (c.group(1), c.group(2))
            if key in seen or c.group(2) in ("size", "empty", "name"):
                continue
            sub = self.function_keys(c.group(1), c.group(2), rel, tables,
                                     seen + (key,))
            if sub:
                keys += [k for k in sub if k not in excluded]
        return keys

    def resolve(self, expr, rel, text, pos, tables, seen=()):
        """The keys of a checkKeys argument; None when it cannot be read"""
        expr = expr.strip()
        # A brace list, or a wordList({...}) / wordList{...} temporary
        m = re.match(r'^(?:(?:Foam::)?wordList\s*)?\(?\s*\{(.*)\}\s*\)?$',
                     expr, re.S)
        if m:
            inner = m.group(1)
            if re.search(r'[A-Za-z_]\w*\s*\(', STRING.sub('""', inner)):
                return None     # something other than literals inside
            return literals(inner)
        m = re.match(r'^(?:Foam::)?(\w+)::dictionaryConstructorTablePtr_'
                     r'\s*->\s*(?:sortedToc|toc)\s*\(\s*\)$', expr)
        if m:
            return [e[0] for e in tables.get(m.group(1), [])]
        m = re.match(r'^(?:Foam::)?(?:(\w+)::)?(\w+)\s*\(\s*\)$', expr)
        if m:
            return self.function_keys(m.group(1), m.group(2), rel, tables,
                                      ((m.group(1), m.group(2)),))
        m = re.match(r'^word\s*\(\s*"(\w+)"\s*\)$', expr)
        if m:
            return [m.group(1)]
        m = re.match(r'^"(\w+)"$', expr)
        if m:
            return [m.group(1)]
        m = re.match(r'^\w+$', expr)
        if m and expr not in seen:
            return self.variable_keys(expr, rel, text, pos, tables,
                                      seen + (expr,))
        return None

    def variable_keys(self, var, rel, text, pos, tables, seen):
        """Keys of wordList variable var: its definition before pos in the
        same file and every var.append(...) of the file"""
        keys, found = [], False
        head = text[:pos]
        defs = list(re.finditer(
            r'\b(?:wordList|List\s*<\s*word\s*>|hashedWordList)\s+%s'
            r'\s*(?:=\s*(?:wordList\s*)?)?([\(\{])' % re.escape(var), head))
        if not defs:
            return None
        d = defs[-1]
        end = balanced(text, d.end() - 1)
        inner = text[d.end():end - 1]
        if d.group(1) == "{":
            inner = "{" + inner + "}"
        sub = self.resolve(inner, rel, text, d.start(), tables, seen)
        if sub is None:
            return None
        keys += sub
        found = True
        for a in re.finditer(r'\b%s\s*\.\s*append\s*\(' % re.escape(var),
                             text):
            end = balanced(text, a.end() - 1)
            sub = self.resolve(text[a.end():end - 1], rel, text, a.start(),
                               tables, seen)
            if sub is None:
                return None
            keys += sub
        return keys if found else None

    def check_keys_calls(self, tables):
        """[(file, line, function, [keys])]; unreadable calls -> problems"""
        calls = []
        for rel, text in self.files.items():
            if rel.endswith("checkedRead.H"):
                continue
            for m in re.finditer(r'\bcheckKeys\s*\(', text):
                # not the definition: inline void checkKeys(const ...
                if re.search(r'\bvoid\s+$', text[:m.start()][-20:]):
                    continue
                end = balanced(text, m.end() - 1)
                args = split_args(text[m.end():end - 1])
                line = line_of(text, m.start())
                if len(args) != 2:
                    self.problems.append(
                        "%s:%d: checkKeys with %d arguments: cannot read "
                        "its keys" % (rel, line, len(args)))
                    continue
                keys = self.resolve(args[1], rel, text, m.start(), tables)
                if keys is None:
                    self.problems.append(
                        "%s:%d: cannot tell the keys of checkKeys(%s, %s): "
                        "write them as a brace list {\"a\", \"b\"}, a "
                        "wordList variable of the same file, a function "
                        "Class::keys() or keys() returning them, or "
                        "Base::dictionaryConstructorTablePtr_->sortedToc() "
                        "(tests/docs/caseKeys.py)"
                        % (rel, line, args[0], " ".join(args[1].split())))
                    continue
                calls.append((rel, line, enclosing(text, m.start()),
                              args[0], keys))
        return calls

    # -- controlDict -----------------------------------------------------------

    def control_dict_keys(self):
        """{key: [file:line]} the solver and library read of controlDict"""
        keys = {}
        for rel, text in self.files.items():
            if not rel.startswith(("applications/solvers", "src")):
                continue
            for m in re.finditer(r'controlDict\s*\(\s*\)', text):
                start = max(text.rfind(";", 0, m.start()),
                            text.rfind("{", 0, m.start()),
                            text.rfind("}", 0, m.start())) + 1
                end = text.find(";", m.end())
                stmt = text[start:end]
                line = line_of(text, m.start())
                for k in literals(stmt):
                    if re.match(r'^\w+$', k):
                        keys.setdefault(k, []).append("%s:%d" % (rel, line))
                bound = re.search(r'\bdictionary\s*&\s*(\w+)\s*=', stmt)
                if bound:
                    var = bound.group(1)
                    for u in re.finditer(
                            r'\b%s\s*\.\s*\w+(?:\s*<[^>]*>)?\s*\(\s*"(\w+)"'
                            % var, text[end:]):
                        keys.setdefault(u.group(1), []).append(
                            "%s:%d" % (rel, line_of(text, end + u.start())))
                    for u in re.finditer(r'\(\s*%s\s*,\s*"(\w+)"' % var,
                                         text[end:]):
                        keys.setdefault(u.group(1), []).append(
                            "%s:%d" % (rel, line_of(text, end + u.start())))
            # controlDict read as a file before Time exists: a fileName
            # built with "controlDict", an IFstream of it, a dictionary
            # of that stream, and the keys read from the dictionary
            for f in re.finditer(r'\bfileName\s+(\w+)\s*\(([^;]*)\)\s*;',
                                 text):
                if '"controlDict"' not in f.group(2):
                    continue
                for st in re.finditer(r'\bIFstream\s+(\w+)\s*\(\s*%s\s*\)'
                                      % f.group(1), text):
                    for d in re.finditer(r'\bdictionary\s+(\w+)\s*\(\s*%s'
                                         r'\s*\)' % st.group(1), text):
                        var = d.group(1)
                        for u in re.finditer(
                                r'\b%s\s*\.\s*\w+(?:\s*<[^>]*>)?\s*\(\s*'
                                r'"(\w+)"' % var, text[d.end():]):
                            keys.setdefault(u.group(1), []).append(
                                "%s:%d" % (rel, line_of(
                                    text, d.end() + u.start())))
        return keys

    # -- emFDScheme ------------------------------------------------------------

    def fd_keys(self):
        """{key: [file:line]} of emFDScheme's input file"""
        keys = {}
        base = "applications/utilities/emFDScheme/"
        pats = [
            re.compile(r'\bin\s*\.\s*\w+\s*\(\s*"(\w+)"'),
            re.compile(r'\bonOff\s*\(\s*in\s*,\s*"(\w+)"'),
            re.compile(r'\{\s*"(\w+)"\s*,\s*\w+::\w+\s*\}'),
        ]
        for rel, text in self.files.items():
            if not rel.startswith(base) or rel.endswith(("inputFile.C",
                                                         "inputFile.H")):
                continue
            for p in pats:
                for m in p.finditer(text):
                    keys.setdefault(m.group(1), []).append(
                        "%s:%d" % (rel, line_of(text, m.start())))
        return keys


def enclosing(text, pos):
    """The function a position lies in: the last line before pos that starts
    at column 0 with a (qualified) name, alone or before '('"""
    best = ""
    for m in re.finditer(r'^(?:[\w:<>,*&]+[ \t]+)*([A-Za-z_~][\w:~]*)[ \t]*(?:\(.*)?$',
                         text[:pos], re.M):
        name = m.group(1)
        if name.endswith(":") or name in ("namespace", "class", "struct",
                                          "return", "if", "for", "while"):
            continue
        best = name
    return best


class Reference:
    """The sections of doc/case-reference.md"""

    def __init__(self, path):
        self.sections = []
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        cur = None
        fence = False
        for no, line in enumerate(lines, 1):
            if line.startswith("```"):
                fence = not fence
            if not fence and re.match(r'^#{1,6}\s', line):
                cur = {"title": line.lstrip("#").strip(), "line": no,
                       "files": [], "keys": {}, "text": []}
                self.sections.append(cur)
                continue
            if cur is None:
                continue
            cur["text"].append(line)
            if fence:
                continue
            m = re.match(r'^\s*Read by:\s*(.*)$', line)
            if m:
                cur["files"] += re.findall(r'`([^`]+)`', m.group(1))
            m = re.match(r'^\|\s*`([A-Za-z_]\w*)`\s*\|', line)
            if m:
                cur["keys"].setdefault(m.group(1), no)
        for s in self.sections:
            s["text"] = "\n".join(s["text"])

    def for_file(self, rel):
        return [s for s in self.sections if rel in s["files"]]


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    root = os.path.abspath(args[0] if args else
                           os.path.join(os.path.dirname(__file__), "..", ".."))
    listing = "--list" in argv
    src = Sources(root)
    tables = src.selection_tables()
    calls = src.check_keys_calls(tables)
    enums = src.enum_tables() + src.name_lists() + src.pair_tables()
    cdict = src.control_dict_keys()
    fd = src.fd_keys()

    if listing:
        for rel, line, fn, dname, keys in calls:
            print("checkKeys %s:%d %s(%s): %s" % (rel, line, fn, dname,
                                                  " ".join(keys)))
        for base, entries in sorted(tables.items()):
            print("table %s: %s" % (base, " ".join(e[0] for e in entries)))
        for rel, line, var, names in enums:
            print("Enum %s:%d %s: %s" % (rel, line, var, " ".join(names)))
        print("controlDict: %s" % " ".join(sorted(cdict)))
        print("emFDScheme: %s" % " ".join(sorted(fd)))
        for p in src.problems:
            print("problem: " + p)
        return 0

    ref = Reference(os.path.join(root, REFERENCE))
    passed, failed = [0], [0]

    def report(name, errors):
        if errors:
            failed[0] += 1
            for e in errors:
                print("FAIL %s: %s" % (name, e))
        else:
            passed[0] += 1
            print("PASS %s" % name)

    def where_any(files):
        with_sections = [f for f in files if ref.for_file(f)]
        return " or ".join(where(f) for f in (with_sections or files[:1]))

    def where(rel):
        secs = ref.for_file(rel)
        if secs:
            return "the table of %s (line %d of %s), whose 'Read by:' " \
                "names %s" % (" or ".join("'%s'" % s["title"] for s in secs),
                              secs[0]["line"], REFERENCE, rel)
        return "a section of %s with a line 'Read by: `%s`' (no section " \
            "names that file yet)" % (REFERENCE, rel)

    # Anything the extraction could not read fails
    report("extraction of the accepted keys", src.problems)

    # Every checkKeys list
    accepted = {}       # file -> set of keys and names it accepts
    for rel, line, fn, dname, keys in calls:
        accepted.setdefault(rel, set()).update(keys)
        documented = set()
        for s in ref.for_file(rel):
            documented.update(s["keys"])
        missing = [k for k in keys if k not in documented]
        report("checkKeys %s:%d (%s)" % (rel, line, fn), [
            "key '%s' of the dictionary %s checks (checkKeys(%s, {%s}) in "
            "%s) is not documented: add a row | `%s` | type | unit | default "
            "| valid range | required? | meaning | to %s"
            % (k, dname, dname, ", ".join(keys), fn, k, where(rel))
            for k in missing])

    # Every selection table and Enum table: its names documented
    for base, entries in sorted(tables.items()):
        errors = []
        for name, cls, files, rel, line in entries:
            for f in files:
                accepted.setdefault(f, set()).add(name)
            texts = "\n".join(s["title"] + "\n" + s["text"]
                              for f in files for s in ref.for_file(f))
            if "`%s`" % name not in texts:
                errors.append(
                    "selection name '%s' (class %s, %s:%d, table %s) is not "
                    "documented: write `%s` in %s"
                    % (name, cls, rel, line, base, name,
                       where_any(files)))
        report("selection names of %s" % base, errors)
    for rel, line, var, names in enums:
        accepted.setdefault(rel, set()).update(names)
        texts = "\n".join(s["title"] + "\n" + s["text"]
                          for s in ref.for_file(rel))
        report("names of %s (%s:%d)" % (var, rel, line), [
            "name '%s' of %s (%s:%d) is not documented: write `%s` in %s"
            % (n, var, rel, line, n, where(rel))
            for n in names if "`%s`" % n not in texts])

    # controlDict and emFDScheme: keys with the files that read them
    for label, keys in (("system/controlDict", cdict),
                        ("emFDScheme input", fd)):
        errors = []
        for k, places in sorted(keys.items()):
            for p in places:
                accepted.setdefault(p.split(":")[0], set()).add(k)
            files = sorted({p.split(":")[0] for p in places})
            documented = set()
            for f in files:
                for s in ref.for_file(f):
                    documented.update(s["keys"])
            if k not in documented:
                errors.append(
                    "%s key '%s' (read at %s) is not documented: add a row "
                    "| `%s` | ... | to %s"
                    % (label, k, ", ".join(places), k, where_any(files)))
        report("%s keys" % label, errors)

    # Every section: its files exist, its keys are accepted by them
    for s in ref.sections:
        if not s["files"] and not s["keys"]:
            continue
        errors = []
        if s["keys"] and not s["files"]:
            errors.append("section '%s' (line %d) has key rows but no "
                          "'Read by:' line naming the sources that read "
                          "them" % (s["title"], s["line"]))
        ok = set()
        for f in s["files"]:
            if not os.path.isfile(os.path.join(root, f)):
                errors.append("section '%s' (line %d): 'Read by:' names "
                              "%s, which does not exist"
                              % (s["title"], s["line"], f))
            ok |= accepted.get(f, set())
        for k, no in sorted(s["keys"].items(), key=lambda x: x[1]):
            if s["files"] and k not in ok:
                errors.append(
                    "%s line %d: key '%s' of section '%s' is accepted by "
                    "none of %s (no checkKeys list, selection table or read "
                    "of them names it): remove the row, or fix its name"
                    % (REFERENCE, no, k, s["title"], ", ".join(s["files"])))
        report("section '%s'" % s["title"], errors)

    print("docs: %d passed, %d failed" % (passed[0], failed[0]))
    return 1 if failed[0] else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
