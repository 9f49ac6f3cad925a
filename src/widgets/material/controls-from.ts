/**
 * `controls-from="id"`: a <pbr-material> with no panel of its own, driven by the panel (and the
 * dragging) of the <pbr-material id="id"> beside it, so a wrong/right pair has one panel for both
 * pictures. The follower copies every change the reader makes on the leader, except the
 * parameters in which the two differed when they were paired: those are what the pair compares
 * (the mistake switched on, the other albedo) and stay as the follower's attributes set them.
 */
import { isReaderChange, type ChangeSource } from '../../state/schema';
import type { ChangeDetail } from '../base/element';

/** What the follower needs of itself and of its leader. */
export interface PairMember extends HTMLElement {
  setParam(name: string, value: unknown, source?: ChangeSource): boolean;
}

export interface PanelLink {
  /** The leader (its label names it in the follower's note), or null when there is no leader. */
  readonly leader: PairMember | null;
  disconnect(): void;
}

/** Listen to the leader's changes and apply the shared ones to the follower (`attributes`: parameter name -> attribute). */
export function linkPanel(follower: PairMember, id: string, attributes: ReadonlyMap<string, string>): PanelLink {
  const root = follower.getRootNode() as Document | ShadowRoot;
  const found = root.getElementById?.(id) ?? null;
  if (!found || found.localName !== follower.localName || found === follower) return { leader: null, disconnect: () => {} };
  const leader = found as PairMember;
  // Compared as attributes: the leader may not be upgraded yet (a follower placed before it).
  const own = new Set([...attributes].filter(([, attr]) => leader.getAttribute(attr) !== follower.getAttribute(attr)).map(([name]) => name));
  const onChange = (e: Event) => {
    const { name, value: v, source } = (e as CustomEvent<ChangeDetail>).detail;
    if (isReaderChange(source) && !own.has(name)) follower.setParam(name, v, 'link');
  };
  leader.addEventListener('change', onChange);
  return { leader, disconnect: () => leader.removeEventListener('change', onChange) };
}
