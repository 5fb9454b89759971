r"""The paper's notation, written once: mathtext labels and their HTML rendering.

Every axis label, legend entry and caption of the figures names a symbol through
:data:`SYMBOLS` (``label("omega0")`` is ``$\omega_o$`` everywhere), so a symbol has
one spelling across all figures.  The paper writes the nominal values with a roman
subscript o (``\omega_{\rm o}``, ``\mathcal{W}_{\rm o}``, ``\tau_{n\rm o}``); drillsim
writes them ``\omega_o``, ``\mathcal{W}_o``, ``\tau_{no}``, ``\bar v_o``, ``T_o``.

Captions, parameters and claims carry the same mathematics between dollar signs.
matplotlib's mathtext draws it in the figures, MathJax in the docs, and
:func:`tex_to_html` turns it into plain HTML (Unicode letters, combining accents,
``<sub>``/``<sup>``) for the gallery, which must read offline without a script
from a content delivery network.

Examples
--------
>>> from drillsim.drawing.notation import label, tex_to_html
>>> label("omega0")
'$\\omega_o$'
>>> tex_to_html(r"$\omega_o + \dot\varphi$ above $\omega_o^s$")
'<span class="math">ω<sub><i>o</i></sub> + φ̇</span> above <span class="math">ω<sub><i>o</i></sub><sup><i>s</i></sup></span>'
"""

from __future__ import annotations

import html
import re

__all__ = ["SYMBOLS", "label", "tex_to_html", "strip_math"]

#: Every symbol the figures draw, by drillsim's name for it, in mathtext (no dollars).
SYMBOLS = {
    "tau": r"\tau",                         # dimensionless time
    "tau_bar": r"\bar\tau",                 # stretched time of the fast subsystem
    "u": r"u", "du": r"\dot u",
    "phi": r"\varphi", "dphi": r"\dot\varphi",
    "omega0": r"\omega_o",                  # the imposed rotary speed
    "omega_s": r"\omega_o^s",               # the axial bifurcation speed 2 sqrt(2 psi/n)
    "speed": r"\omega_o + \dot\varphi",     # the bit's angular speed
    "tau_n": r"\tau_n", "tau_n0": r"\tau_{no}",
    "tb_n": r"\bar\tau_n", "tb_n0": r"\bar\tau_{no}", "vb0": r"\bar v_o", "v0": r"v_o",
    "w1": r"w_1", "w2": r"w_2",
    "n": r"n", "psi": r"\psi", "beta": r"\beta", "lam": r"\lambda", "lam_n": r"\lambda_n",
    "W0": r"\mathcal{W}_o", "W0/lam": r"\mathcal{W}_o/\lambda",
    "W0-lam": r"\mathcal{W}_o - \lambda", "T0": r"T_o",
    "G_a": r"G_a", "g": r"g", "gbar": r"\bar g",
    "friction_fast": r"\lambda_n \bar g",                  # friction of the fast subsystem
    "friction": r"\lambda_n g",
    "friction_torque": r"n(1-\beta)\lambda_n g",           # its share of the torque (3.2)
    "mean_g": r"\langle g\rangle",
    "mean_friction": r"\lambda_n\langle g\rangle_t",
    "std_dphi": r"\mathrm{std}(\dot\varphi)",
}


def label(name: str, text: str | None = None) -> str:
    """``$symbol$`` for ``name`` in :data:`SYMBOLS`, optionally after some words.

    ``label("omega0", "rotary speed")`` is ``"rotary speed $\\omega_o$"``.
    """
    if name not in SYMBOLS:
        raise ValueError(f"no symbol {name!r}; known: {', '.join(SYMBOLS)}")
    math = f"${SYMBOLS[name]}$"
    return f"{text} {math}" if text else math


# ----------------------------------------------------------------------------- TeX -> HTML

_GREEK = {
    "alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "epsilon": "ϵ", "varepsilon": "ε",
    "zeta": "ζ", "eta": "η", "theta": "θ", "kappa": "κ", "lambda": "λ", "mu": "μ", "nu": "ν",
    "xi": "ξ", "pi": "π", "rho": "ρ", "sigma": "σ", "tau": "τ", "phi": "ϕ", "varphi": "φ",
    "chi": "χ", "psi": "ψ", "omega": "ω", "Gamma": "Γ", "Delta": "Δ", "Theta": "Θ",
    "Lambda": "Λ", "Pi": "Π", "Sigma": "Σ", "Phi": "Φ", "Psi": "Ψ", "Omega": "Ω",
}
_SYMBOL = {
    "int": "∫", "sum": "∑", "infty": "∞", "approx": "≈", "sim": "∼", "le": "≤", "leq": "≤",
    "ge": "≥", "geq": "≥", "ne": "≠", "neq": "≠", "times": "×", "cdot": "·", "pm": "±",
    "to": "→", "rightarrow": "→", "Rightarrow": "⇒", "Leftrightarrow": "⇔", "in": "∈",
    "ll": "≪", "gg": "≫", "propto": "∝", "partial": "∂", "prime": "′", "ldots": "…",
    "dots": "…", "langle": "⟨", "rangle": "⟩", "quad": "\u2003", ",": "\u2009", ";": "\u2005",
    "!": "", " ": " ", "{": "{", "}": "}", "%": "%", "_": "_", "mid": "|", "vert": "|",
    "lfloor": "⌊", "rfloor": "⌋", "max": "max", "min": "min", "exp": "exp", "log": "log",
    "sin": "sin", "cos": "cos", "ln": "ln",
}
_ACCENT = {"dot": "\u0307", "ddot": "\u0308", "bar": "\u0304", "overline": "\u0305",
           "hat": "\u0302", "tilde": "\u0303"}
_CALLIGRAPHIC = {"W": "𝒲", "O": "𝒪", "L": "ℒ", "F": "ℱ", "N": "𝒩"}
_UPRIGHT = ("mathrm", "text", "rm", "operatorname", "mathit")
_IGNORED = ("left", "right", "big", "Big", "displaystyle")
_TOKEN = re.compile(r"\\([A-Za-z]+|.)|([{}_^])|(\s+)|([A-Za-z])|(.)", re.S)


class _Parser:
    """Recursive descent over the tokens of one formula (the inside of ``$...$``)."""

    def __init__(self, tex):
        self.tex = tex
        self.tokens = [m for m in _TOKEN.finditer(tex)]
        self.i = 0

    def error(self, why):
        return ValueError(f"tex_to_html: {why} in ${self.tex}$")

    def peek(self):
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def take(self):
        tok = self.peek()
        if tok is None:
            raise self.error("unexpected end")
        self.i += 1
        return tok

    def sequence(self, stop=None):
        out = []
        while True:
            tok = self.peek()
            if tok is None:
                if stop is not None:
                    raise self.error("missing '}'")
                return "".join(out)
            if stop is not None and tok.group(2) == "}":
                self.i += 1
                return "".join(out)
            out.append(self.atom_with_scripts())

    def skip_space(self):
        while (tok := self.peek()) is not None and tok.group(3):
            self.i += 1

    def group(self, upright=False):
        """A ``{...}`` group or a single atom (the argument of a command or script)."""
        self.skip_space()
        tok = self.peek()
        if tok is not None and tok.group(2) == "{":
            self.i += 1
            if upright:
                return self.upright_text()
            return self.sequence(stop="}")
        if upright:
            return html.escape(self.take().group(0))
        return self.atom()

    def upright_text(self):
        depth, out = 0, []
        while True:
            tok = self.take()
            if tok.group(2) == "{":
                depth += 1
            elif tok.group(2) == "}":
                if depth == 0:
                    return "".join(out)
                depth -= 1
            else:
                out.append(html.escape(tok.group(0)))

    def atom_with_scripts(self):
        base = self.atom()
        while True:
            tok = self.peek()
            if tok is None or tok.group(2) not in ("_", "^"):
                return base
            self.i += 1
            tag = "sub" if tok.group(2) == "_" else "sup"
            base += f"<{tag}>{self.group()}</{tag}>"

    def atom(self):
        tok = self.take()
        command, brace, space, letter, other = tok.groups()
        if letter:
            return f"<i>{letter}</i>"
        if space:
            return " "
        if brace == "{":
            return self.sequence(stop="}")
        if brace:
            raise self.error(f"unexpected {brace!r}")
        if other is not None:
            return {"-": "−", "'": "′", "<": "&lt;", ">": "&gt;", "&": "&amp;"}.get(other, other)
        return self.command(command)

    def command(self, name):
        if name.isalpha():
            self.skip_space()           # as in TeX, a space ends a control word
        if name in _GREEK:
            return _GREEK[name]
        if name in _SYMBOL:
            return _SYMBOL[name]
        if name in _IGNORED:
            return ""
        if name in _ACCENT:
            base = self.group()
            if base.endswith("</i>"):     # the accent inside the italic, on its letter
                return base[:-4] + _ACCENT[name] + "</i>"
            return base + _ACCENT[name]
        if name in _UPRIGHT:
            return self.group(upright=True)
        if name == "mathcal":
            inner = self.group(upright=True)
            return _CALLIGRAPHIC.get(inner, inner)
        if name == "frac":
            num, den = self.group(), self.group()
            top = num if _simple(num, product=True) else f"({num})"
            return f"{top}/{den if _simple(den) else f'({den})'}"
        if name == "sqrt":
            arg = self.group()
            return f"√{arg}" if _simple(arg) else f"√({arg})"
        raise self.error(f"unknown command \\{name}")


def _simple(rendered, product=False):
    """No parentheses needed around ``rendered``: one symbol (with an accent or a script),
    a number, or (``product``) a product without operators such as ``2π``."""
    text = re.sub(r"<sub>.*?</sub>|<sup>.*?</sup>|</?i>", "", rendered)
    text = re.sub("[\u0300-\u036f]", "", text)
    if product:
        return not re.search(r"[\s+−/·=<>(),]", text)
    return len(text) <= 1 or text.replace(".", "").isdigit()


_OPERATORS = "&lt;|&gt;|[+−=±×∈≤≥≈≠∼→⇔⇒≪≫∝]"


def _spaced(body):
    """Spaces around binary operators and relations, none after a unary sign."""
    body = re.sub(rf"\s*({_OPERATORS})\s*", r" \1 ", body)
    body = re.sub(rf"(^|[(\[{{]|<su[bp]>|(?:{_OPERATORS}) )\s*([+−]) ", r"\1\2", body)
    return re.sub(r" {2,}", " ", body).strip()


def tex_to_html(text: str) -> str:
    """``text`` with each ``$...$`` formula as HTML, the rest escaped.

    The formulas use the TeX subset of :data:`SYMBOLS` and the captions (Greek
    letters, accents, scripts, ``\\frac``, ``\\sqrt``, ``\\mathcal``, ``\\langle``,
    relations); an unknown command raises ``ValueError`` rather than showing TeX.
    ``\\$`` is a literal dollar sign.
    """
    parts = re.split(r"(?<!\\)\$", str(text))
    if len(parts) % 2 == 0:
        raise ValueError(f"tex_to_html: unbalanced '$' in {text!r}")
    out = []
    for k, part in enumerate(parts):
        if k % 2 == 0:
            out.append(html.escape(part.replace("\\$", "$"), quote=False))
        else:
            body = _spaced(_Parser(part).sequence().replace("</i><i>", ""))
            out.append(f'<span class="math">{body}</span>')
    return "".join(out)


def strip_math(text: str) -> str:
    """``text`` with the dollar signs removed and the HTML of :func:`tex_to_html` as plain
    Unicode (for places that show no markup, such as an image's ``alt`` text)."""
    return html.unescape(re.sub(r"<[^>]+>", "", tex_to_html(text)))
