// TEMPORARY shim while the widgets move onto src/widgets/base/: delete once nothing imports it.
import PLOT_CSS from './base/plots.css?inline';
export { schemaControl, fieldset, type Control } from './base/controls';
export { setAttrs, svgEl, svgText, svgPoint, type Attrs } from './base/svg';
export { sig, percent, signed } from '../format';
export { downloadText } from './base/download';
export const PLOT_STYLES: string = PLOT_CSS;
import { renderMessageBox } from './base/messages';
export const renderMessages = renderMessageBox;
