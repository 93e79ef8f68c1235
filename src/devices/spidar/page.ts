// The page's SPIDAR-H controls: the Connect/Disconnect button (its click is the user gesture Web Serial's
// chooser needs), the guided Calibrate step, calibration export (a JSON download) and import (a file),
// and DISARM whenever the page is hidden or left.
import { defineCatalog, fill } from '../../i18n/catalog';
import { currentLang, onLangChange } from '../../i18n/lang';
import type { Label } from '../../schema/param';
import type { SpidarHostApi } from './host';
import { labelOf } from './labels';

const PAGE_TEXT = defineCatalog('spidar page', {
  connect: { en: 'Connect SPIDAR-H', ja: 'SPIDAR-H を接続' },
  disconnect: { en: 'Disconnect SPIDAR-H', ja: 'SPIDAR-H を切断' },
  imported: {
    en: 'SPIDAR-H calibration imported from {file} and saved in this browser.',
    ja: 'SPIDAR-H のキャリブレーションを {file} から読み込み、このブラウザに保存しました。',
  },
  notUsed: {
    en: 'The calibration in {file} was not used: {why}.',
    ja: '{file} のキャリブレーションは使いませんでした：{why}。',
  },
});

export interface SpidarControls {
  connect: HTMLButtonElement;
  calibration: HTMLElement;
  calibrate: HTMLButtonElement;
  exportButton: HTMLButtonElement;
  importInput: HTMLInputElement;
}

/** Wire the controls; returns the function that brings the buttons up to date with the link. */
export function wireSpidarControls(
  host: SpidarHostApi,
  ui: SpidarControls,
  doc: Document,
  notify: (text: Label, level: 'info' | 'error') => void,
): () => void {
  ui.connect.addEventListener('click', () => void (host.active ? host.disconnect() : host.requestConnect()));
  ui.calibrate.addEventListener('click', () => void host.calibrate().catch(() => undefined));
  ui.exportButton.addEventListener('click', () => {
    const json = host.exportCalibration();
    const cal = host.calibration();
    if (!json || !cal) return;
    const a = doc.createElement('a');
    a.href = URL.createObjectURL(new Blob([json], { type: 'application/json' }));
    a.download = `spidar-calibration-${cal.deviceId.toString(16)}.json`;
    a.click();
    // The download has taken its copy once the click is handled.
    setTimeout(() => URL.revokeObjectURL(a.href), 0);
  });
  const importFile = async () => {
    const file = ui.importInput.files?.[0];
    ui.importInput.value = '';
    if (!file) return;
    try {
      await host.importCalibration(await file.text());
      notify(fill(PAGE_TEXT.imported, { file: file.name }), 'info');
    } catch (e) {
      notify(fill(PAGE_TEXT.notUsed, { file: file.name, why: labelOf(e) }), 'error');
    }
  };
  ui.importInput.addEventListener('change', () => void importFile());
  const visible = () => host.setVisible(doc.visibilityState !== 'hidden');
  doc.addEventListener('visibilitychange', visible);
  doc.defaultView?.addEventListener('pagehide', () => host.setVisible(false));
  doc.defaultView?.addEventListener('pageshow', visible);
  const refresh = () => {
    const s = host.status();
    // Left enabled without Web Serial: a click says why nothing can connect.
    ui.connect.textContent = (host.active ? PAGE_TEXT.disconnect : PAGE_TEXT.connect)[currentLang()];
    ui.calibration.hidden = !s.live;
  };
  onLangChange(refresh);
  return refresh;
}
