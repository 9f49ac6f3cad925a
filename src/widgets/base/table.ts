/** The read-out tables of the widgets: a caption, then one row per (label, value), labels as row headers. */

/** A row: label, value, and an optional class for the row (e.g. the term linked to the picture). */
export type TableRow = readonly [label: string, value: string, rowClass?: string];

export function valueTable(caption: string, rows: readonly TableRow[]): HTMLTableElement {
  const table = document.createElement('table');
  const cap = document.createElement('caption');
  cap.textContent = caption;
  table.append(cap);
  for (const [label, value, rowClass] of rows) {
    const tr = document.createElement('tr');
    if (rowClass) tr.className = rowClass;
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = label;
    const td = document.createElement('td');
    td.textContent = value;
    tr.append(th, td);
    table.append(tr);
  }
  return table;
}
