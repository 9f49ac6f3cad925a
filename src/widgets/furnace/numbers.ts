/**
 * The numbers table under <pbr-furnace>'s picture: one row per sphere (roughness, metallic, the
 * ground truth's and the fast path's reflected energy at the centre and over the sphere), the
 * selected sphere's row marked.
 */
import { energy, fmtList, range, type FurnaceReadout } from './readout';

/** Fill the table body with the readout's spheres; row `selected` (-1: none) gets class "selected". */
export function renderNumbers(body: HTMLTableSectionElement, r: FurnaceReadout, selected: number): void {
  const rows = r.spheres.map((s, index) => {
    const tr = document.createElement('tr');
    if (index === selected) tr.className = 'selected';
    const cells = [fmtList(s.roughness), fmtList(s.metallic), energy(s.truth.centre), range(s.truth), energy(s.fast.centre), range(s.fast)];
    cells.forEach((text, k) => {
      const cell = document.createElement(k === 0 ? 'th' : 'td');
      if (k === 0) (cell as HTMLTableCellElement).scope = 'row';
      cell.textContent = text;
      tr.append(cell);
    });
    return tr;
  });
  body.replaceChildren(...rows);
}
