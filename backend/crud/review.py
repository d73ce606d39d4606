"""Review comments and verdicts on revisions."""

from __future__ import annotations

from sqlalchemy import select
from sqlalchemy.orm import Session

from backend.models import Comment, Review, ReviewState, User


def add_comment(
    session: Session,
    revision_id: int,
    author: User,
    *,
    body: str,
    processor: str | None,
    state: str | None,
    line: int | None,
) -> Comment:
    comment = Comment(
        revision_id=revision_id, author_id=author.id, body=body, processor=processor, state=state, line=line
    )
    session.add(comment)
    session.commit()
    return comment


def comments(session: Session, revision_id: int, processor: str | None = None) -> list[Comment]:
    query = select(Comment).where(Comment.revision_id == revision_id)
    if processor is not None:
        query = query.where(Comment.processor == processor)
    return list(session.scalars(query.order_by(Comment.id)))


def set_review(
    session: Session, revision_id: int, reviewer: User, state: ReviewState, comment: str
) -> Review:
    """Record a verdict; the newest verdict is the revision's review state (the history stays)."""
    review = Review(revision_id=revision_id, reviewer_id=reviewer.id, state=state, comment=comment)
    session.add(review)
    session.commit()
    return review


def reviews(session: Session, revision_id: int) -> list[Review]:
    return list(session.scalars(select(Review).where(Review.revision_id == revision_id).order_by(Review.id)))
