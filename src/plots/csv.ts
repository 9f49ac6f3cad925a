/**
 * CSV of plotted data: `# key=value` comment lines with the parameters, one header row, then one
 * row per sample. Numbers are written with `String(x)` (the shortest text that reads back to the
 * same float64, ECMA-262 Number::toString), so a parse returns exactly the plotted values.
 */

export interface CsvTable {
  /** Parameters of the plot, written as `# key=value` lines before the header. */
  meta: Record<string, string>;
  columns: string[];
  rows: number[][];
}

const SAFE_TEXT = /^[^\r\n=#,"]*$/;

function checkText(text: string, what: string): void {
  if (!SAFE_TEXT.test(text)) throw new Error(`CSV ${what} ${JSON.stringify(text)} has a reserved character`);
}

export function toCsv(table: CsvTable): string {
  const lines: string[] = [];
  for (const [key, value] of Object.entries(table.meta)) {
    checkText(key, 'key');
    if (/[\r\n]/.test(value)) throw new Error(`CSV meta value for ${key} has a line break`);
    lines.push(`# ${key}=${value}`);
  }
  for (const c of table.columns) checkText(c, 'column');
  lines.push(table.columns.join(','));
  for (const row of table.rows) {
    if (row.length !== table.columns.length) throw new Error('CSV row length differs from the header');
    lines.push(row.map((x) => String(x)).join(','));
  }
  return `${lines.join('\n')}\n`;
}

export function parseCsv(text: string): CsvTable {
  const meta: Record<string, string> = {};
  const rows: number[][] = [];
  let columns: string[] | null = null;
  for (const raw of text.split(/\r?\n/)) {
    if (raw === '') continue;
    if (raw.startsWith('# ')) {
      const eq = raw.indexOf('=');
      if (eq < 0) throw new Error(`CSV comment without "=": ${raw}`);
      meta[raw.slice(2, eq)] = raw.slice(eq + 1);
    } else if (columns === null) {
      columns = raw.split(',');
    } else {
      const cells = raw.split(',');
      if (cells.length !== columns.length) throw new Error(`CSV row has ${cells.length} cells, header ${columns.length}`);
      rows.push(cells.map((c) => (c === 'NaN' ? NaN : Number(c))));
    }
  }
  if (columns === null) throw new Error('CSV has no header row');
  return { meta, columns, rows };
}
