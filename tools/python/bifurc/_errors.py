"""The errors of the bifurc package (docs/python.md, "Errors").

The C++ library reports bad input as one line, the same the CLI prints after `bifurc: error: `:

    scenarios/pig.yaml:12:5: phantom.artery.branch_angle_deg: must be in (0, 90) (got 120)
    --set pipeline.nope=1: pipeline.nope: unknown key (...)

Those become InputError (a ValueError) whose str() is exactly that line, with the parts it
names parsed into attributes: `file`, `line`, `column`, `key`, `value` (without the quotes the
message may put around it), `override` (the --set KEY=VALUE it names); None when the line does
not name one. An unknown key is the subclass UnknownKeyError.
"""

__all__ = ["InputError", "UnknownKeyError"]

# file:line:col: KEY: what (got VALUE)  -- each part optional but the message. Compiled when the
# first error is made: `re` costs a tenth of `import bifurc` otherwise.
_patterns = None


def _compiled():
    global _patterns
    if _patterns is None:
        import re
        _patterns = (re.compile(r"^(?P<file>.+?):(?P<line>\d+):(?P<column>\d+): (?P<rest>.*)$", re.S),
                     re.compile(r"^--set (?P<assignment>[^:]*?): (?P<rest>.*)$", re.S),
                     re.compile(r"^(?P<key>[A-Za-z_][\w.\[\]-]*): (?P<rest>.*)$", re.S),
                     re.compile(r"\(got (?P<value>.*)\)\s*$", re.S))
    return _patterns


class InputError(ValueError):
    """Bad input (a scenario, key, value, file or array): str(e) is the CLI's one-line message.

    Attributes: message (the line), file, line, column (the location in a YAML file, when
    named), key (the dotted key, when named), value (the offending value as text, when named),
    override (the --set KEY=VALUE, when the error is an override's).
    """

    def __init__(self, message):
        super().__init__(message)
        self.message = message
        self.file = self.line = self.column = self.key = self.value = self.override = None
        located, assignment, keyed, got = _compiled()
        rest = message
        m = located.match(rest)
        if m:
            self.file, self.line, self.column = m["file"], int(m["line"]), int(m["column"])
            rest = m["rest"]
        m = assignment.match(rest)
        if m:
            self.override, rest = m["assignment"], m["rest"]
        m = keyed.match(rest)
        if m:
            self.key = m["key"]
        m = got.search(message)
        if m:
            value = m["value"]
            if len(value) >= 2 and value[0] == value[-1] and value[0] in "'\"":
                value = value[1:-1]
            self.value = value


class UnknownKeyError(InputError):
    """A key that the scenario (or a config section) does not have."""


def _make(message):
    """The exception for a message of the library (called by the extension)."""
    cls = UnknownKeyError if "unknown key" in message else InputError
    return cls(message)
