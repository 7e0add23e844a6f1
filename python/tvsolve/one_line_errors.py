"""One-line TypeErrors for arguments of the wrong type.

pybind11 refuses an argument whose type does not match a function's signature with a message
of several lines (every signature, a blank line, what the call gave). The rest of the module
speaks in the CLI's one-line messages; this wraps the functions and methods of `_tvsolve` so
that such a refusal arrives as one line too. Everything else passes through untouched.
"""

import functools

_MARKERS = ("incompatible function arguments", "incompatible constructor arguments")


def one_line(message):
    """pybind11's refusal as one line: what was called, what it was given, what it takes."""
    lines = [line.strip() for line in message.splitlines() if line.strip()]
    head = lines[0].split(".")[0]  # "run(): incompatible function arguments"
    given = [line[len("Invoked with: "):] for line in lines if line.startswith("Invoked with: ")]
    takes = [line for line in lines[1:] if line[:1].isdigit()]
    out = head
    if given:
        out += "; given " + given[0]
    if takes:
        out += "; it takes " + " or ".join(t.split(". ", 1)[-1] for t in takes)
    return out


def _wrap(function):
    @functools.wraps(function)
    def call(*args, **kwargs):
        try:
            return function(*args, **kwargs)
        except TypeError as error:
            text = str(error)
            if "\n" not in text or not any(marker in text for marker in _MARKERS):
                raise
            raise TypeError(one_line(text)) from None

    return call


def install(module):
    """Wraps every function of `module` and every method of its classes, in place."""
    builtin = type(len)
    for name, value in list(vars(module).items()):
        if isinstance(value, builtin):
            setattr(module, name, _wrap(value))
        elif isinstance(value, type):
            for attribute, member in list(vars(value).items()):
                if type(member).__name__ == "instancemethod":
                    setattr(value, attribute, _wrap(member))
