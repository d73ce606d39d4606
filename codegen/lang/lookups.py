"""What an elaboration asked of its environment, so that it can be reused in another one.

An elaboration depends on the model only through the names its code looks up: a state's class
and type, a parameter's type, an extension function's signature, whether a state is public, the
team size. `Recorder` stands in for the `Environment` during one elaboration and writes down each
question with the answer it got; `answers_alike` tells whether another environment gives the same
answers, in which case the elaboration is that environment's too. A suggestion ("did you mean")
reads every name, so an elaboration that made one depends on the whole environment.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import TYPE_CHECKING, Generic, TypeVar, cast

if TYPE_CHECKING:
    from codegen.lang.elaborate import Environment

V = TypeVar("V")

ABSENT = object()  # the answer for a name that is not in the table

# Each question: (table, name). Tables are the fields of Environment; team_size has one name, "".
Questions = dict[tuple[str, str], object]


class _Table(Generic[V]):
    """One table of the environment (states, parameters or functions), answering as a dict does."""

    __slots__ = ("_answers", "_name", "_recorder")

    def __init__(self, table: dict[str, V], name: str, recorder: Recorder):
        self._answers = table
        self._name = name
        self._recorder = recorder

    def _ask(self, key: str) -> V | object:
        answer = self._answers.get(key, ABSENT)
        self._recorder.questions[(self._name, key)] = answer
        return answer

    def get(self, key: str) -> V | None:
        answer = self._ask(key)
        return None if answer is ABSENT else cast(V, answer)

    def __getitem__(self, key: str) -> V:
        answer = self._ask(key)
        if answer is ABSENT:
            raise KeyError(key)
        return cast(V, answer)

    def __contains__(self, key: object) -> bool:
        return isinstance(key, str) and self._ask(key) is not ABSENT

    def __iter__(self) -> Iterator[str]:
        self._recorder.everything = True
        return iter(self._answers)


class _Members:
    """The set of public states, answering membership."""

    __slots__ = ("_members", "_recorder")

    def __init__(self, members: frozenset[str], recorder: Recorder):
        self._members = members
        self._recorder = recorder

    def __contains__(self, key: object) -> bool:
        answer = key in self._members
        if isinstance(key, str):
            self._recorder.questions[("public", key)] = answer
        return answer

    def __iter__(self) -> Iterator[str]:
        self._recorder.everything = True
        return iter(self._members)


class Recorder:
    """An environment's stand-in for one elaboration: the same answers, each one written down."""

    def __init__(self, env: Environment):
        self._env = env
        self.questions: Questions = {}
        self.everything = False  # some answer depended on every name (a suggestion)
        self.states = _Table(env.states, "states", self)
        self.parameters = _Table(env.parameters, "parameters", self)
        self.functions = _Table(env.functions, "functions", self)
        self.public = _Members(env.public, self)

    @property
    def team_size(self) -> int:
        self.questions[("team_size", "")] = self._env.team_size
        return self._env.team_size

    def constant(self, name: str) -> float | int:
        if name == "TEAM_SIZE":
            return self.team_size
        return self._env.constant(name)

    def result(self) -> Questions | None:
        """The questions asked and their answers; None when the answers depended on every name."""
        return None if self.everything else self.questions


def answers_alike(env: Environment, questions: Questions) -> bool:
    """Whether `env` answers each recorded question as the recording's environment did."""
    for (table, key), answer in questions.items():
        if table == "public":
            now: object = key in env.public
        elif table == "team_size":
            now = env.team_size
        else:
            now = getattr(env, table).get(key, ABSENT)
        if now is not answer and now != answer:
            return False
    return True
