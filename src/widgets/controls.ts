// TEMPORARY shim while the widgets move onto src/widgets/base/: delete once nothing imports it.
export { schemaControl, type Control } from './base/controls';
export { renderMessageBox } from './base/messages';
export { unknownAttributes } from './base/attributes';
