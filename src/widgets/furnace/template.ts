/** The shadow DOM of <pbr-furnace>. */
export const FURNACE_TEMPLATE = `
  <figure class="frame">
    <div class="stage">
      <canvas tabindex="0" role="img" aria-describedby="help"></canvas>
      <div class="overlay" aria-hidden="true"></div>
      <div class="selection" hidden></div>
    </div>
    <figcaption class="caption" hidden></figcaption>
    <div class="legend" hidden aria-label="Heat map scale"></div>
    <p class="progress"><span></span> <progress max="1" value="0" aria-label="Ground-truth samples"></progress></p>
    <p class="pick" hidden></p>
    <p class="sr-only live" aria-live="polite"></p>
    <div class="messages" role="status" hidden><ul></ul></div>
    <div class="controls"></div>
    <div class="table-scroll" tabindex="0" role="region" aria-label="Reflected energy table (scrolls sideways)"><table class="numbers">
      <caption>Reflected energy (1 = all the light; centre of the sphere, and its range over the sphere)</caption>
      <thead><tr><th scope="col">Roughness</th><th scope="col">Metallic</th>
        <th scope="col">Ground truth, centre</th><th scope="col">Ground truth, range</th>
        <th scope="col">Fast path, centre</th><th scope="col">Fast path, range</th></tr></thead>
      <tbody></tbody>
    </table></div>
    <p id="help" class="sr-only">Arrow keys select a sphere and read its numbers; H switches the heat map;
      M switches multiple-scattering compensation. Click a sphere to read the pixel under the pointer.</p>
  </figure>`;
