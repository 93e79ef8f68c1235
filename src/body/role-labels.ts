// The bodies' names in words (ja, en), for messages and the HUD: "right hand", "右手".
import { defineCatalog, fill } from '../i18n/catalog';
import type { Label } from '../i18n/lang';
import type { LinkName } from './params';
import { linkOfRole, type Role } from './roles';

export const BODY_TEXT = defineCatalog('body', {
  head: { en: 'head', ja: '頭' },
  chest: { en: 'chest', ja: '胸' },
  waist: { en: 'waist', ja: '腰' },
  upper_arm: { en: 'upper arm', ja: '上腕' },
  forearm: { en: 'forearm', ja: '前腕' },
  hand: { en: 'hand', ja: '手' },
  thigh: { en: 'thigh', ja: '太もも' },
  shank: { en: 'shin', ja: 'すね' },
  foot: { en: 'foot', ja: '足' },
  toe: { en: 'toes', ja: 'つま先' },
  left: { en: 'left', ja: '左' },
  right: { en: 'right', ja: '右' },
  sided: { en: '{side} {link}', ja: '{side}{link}' },
} as const satisfies Record<LinkName | 'left' | 'right' | 'sided', Label>);

export const linkLabel = (link: LinkName): Label => BODY_TEXT[link];

/** A role in words: "head", "left forearm" (左前腕). */
export function roleLabel(role: Role): Label {
  const side = role.startsWith('left_') ? 'left' : role.startsWith('right_') ? 'right' : undefined;
  const link = linkLabel(linkOfRole(role));
  return side ? fill(BODY_TEXT.sided, { side: BODY_TEXT[side], link }) : link;
}
