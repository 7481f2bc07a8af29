"""clorm typed predicates derived from a domain's signature: one per fluent and action signature.

Each (name, arity) of the signature's ``fluent/1`` and ``action/1`` atoms becomes a
:class:`clorm.Predicate` with one constant field per argument (``arg1``, ``arg2``, ...), built
from the grounded signature, so the classes and the .lp file cannot drift apart.
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import lru_cache

import clingo
from clorm import ConstantField, FactBase, Predicate, unify

from workbench.domain import Domain, load_domain

__all__ = ["fluent_predicates", "action_predicates", "state_facts"]


def _predicate(name: str, arity: int) -> type[Predicate]:
    fields = {f"arg{k + 1}": ConstantField for k in range(arity)}
    meta = type("Meta", (), {"name": name})
    title = "".join(part.capitalize() for part in name.split("_")) + str(arity)
    return type(title, (Predicate,), {**fields, "Meta": meta})


@lru_cache(maxsize=8)
def _predicates(signatures: frozenset[tuple[str, int]]) -> tuple[type[Predicate], ...]:
    return tuple(_predicate(name, arity) for name, arity in sorted(signatures))


def fluent_predicates(domain: Domain | None = None) -> tuple[type[Predicate], ...]:
    """One predicate per fluent signature of the domain, sorted by name and arity."""
    return _predicates((domain or load_domain()).fluent_signatures)


def action_predicates(domain: Domain | None = None) -> tuple[type[Predicate], ...]:
    """One predicate per action signature of the domain, sorted by name and arity."""
    return _predicates((domain or load_domain()).action_signatures)


def state_facts(atoms: Iterable[str], domain: Domain | None = None) -> FactBase:
    """A state's atoms (text) as a typed FactBase; atoms outside the signature are dropped."""
    symbols = [clingo.parse_term(a) for a in atoms]
    return unify(list(fluent_predicates(domain)), symbols)
