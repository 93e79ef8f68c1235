// Japanese lines break between phrases, not inside words ("等身大プロ/ジェクター", "終/了"): BudouX finds the phrases,
// a <wbr> marks each boundary, and the block breaks only there (word-break: keep-all; overflow-wrap: anywhere).
import { HTMLProcessingParser, jaModel } from 'budoux';
import type { Lang } from '../i18n/lang';

let parser: HTMLProcessingParser | undefined;

/** Mark the phrase boundaries of an element's Japanese text as its only line breaks. */
export function breakByPhrase(el: HTMLElement, lang: Lang): void {
  if (lang !== 'ja') return;
  parser ??= new HTMLProcessingParser(jaModel, { separator: el.ownerDocument.createElement('wbr') });
  parser.applyToElement(el);
}
