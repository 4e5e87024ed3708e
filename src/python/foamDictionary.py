"""OpenFOAM dictionaries in Python, read as OpenFOAM reads them: through
`foamDictionary -expand`, so #include, $variables and #eval are resolved by
OpenFOAM itself (no pattern matching on the raw file). Used by
burdenAnalysis, demState, the case tests and the benchmarks; on PYTHONPATH
once etc/bashrc is sourced.
"""
import re
import subprocess


class DictionaryError(ValueError):
    pass


def expanded_text(path):
    """The dictionary file with every include, variable and #eval expanded,
    comments removed."""
    try:
        text = subprocess.run(["foamDictionary", "-precision", "17", "-expand", path],
                              check=True, capture_output=True, text=True).stdout
    except FileNotFoundError:
        raise DictionaryError("foamDictionary not found: source burdenFoam's etc/bashrc first")
    except subprocess.CalledProcessError as e:
        why = (e.stderr or e.stdout or "").strip().splitlines()
        raise DictionaryError(f"'{path}': not readable by foamDictionary"
                              + (f" ({why[-1]})" if why else ""))
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def foam_dict(path):
    """The dictionary as nested Python dicts; every entry that is not a
    sub-dictionary is its value's text (a number, a word, "(x y z)")."""
    root, stack, word = {}, [], ""
    current = root
    for ch in expanded_text(path):
        if ch == "{":
            child = {}
            current[word.strip()] = child
            stack.append(current)
            current, word = child, ""
        elif ch == "}":
            current, word = stack.pop(), ""
        elif ch == ";":
            parts = word.split(None, 1)
            if parts:
                current[parts[0]] = parts[1].strip() if len(parts) == 2 else ""
            word = ""
        else:
            word += ch
    root.pop("", None)
    root.pop("FoamFile", None)
    return root


def number(d, key, path=""):
    """Entry `key` of dictionary d as a float (of a dimensioned entry,
    "[0 2 -1 0 0 0 0] 1.5e-05", its value)."""
    if key not in d:
        raise DictionaryError(f"'{path}': entry '{key}' not found")
    text = d[key].strip()
    if "]" in text:
        text = text[text.rindex("]") + 1:].strip()
    try:
        return float(text)
    except ValueError:
        raise DictionaryError(f"'{path}': entry '{key}' = {d[key]} is not a number")


def vector(d, key, path=""):
    """Entry `key` of dictionary d, "(x y z)", as a tuple of floats."""
    try:
        values = tuple(float(v) for v in d[key].strip("()").split())
    except KeyError:
        raise DictionaryError(f"'{path}': entry '{key}' not found")
    except ValueError:
        raise DictionaryError(f"'{path}': entry '{key}' = {d[key]} is not a vector")
    if len(values) != 3:
        raise DictionaryError(f"'{path}': entry '{key}' = {d[key]} is not a vector")
    return values
