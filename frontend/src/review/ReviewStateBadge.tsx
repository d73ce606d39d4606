// A revision's review state as a badge: open plain, approved green, changes requested amber.
import styles from "./ReviewStateBadge.module.css";
import { REVIEW_STATES, type ReviewState } from "./format";

const LOOK: Readonly<Record<ReviewState, string | undefined>> = {
  open: undefined,
  approved: styles.approved,
  changes_requested: styles.changesRequested,
};

export default function ReviewStateBadge({ state, testId }: { state: ReviewState; testId?: string }) {
  const look = LOOK[state];
  return (
    <span className={look ? `${styles.state} ${look}` : styles.state} data-testid={testId}>
      {REVIEW_STATES[state]}
    </span>
  );
}
