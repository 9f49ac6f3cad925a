/** The message box of a widget: the bad inputs it refused or clamped, one list item each. */

/**
 * Show `messages` in a widget's message box (a <ul>, or a container holding one), hidden when
 * empty. Text only: a message quotes the page's input, which must never become markup.
 */
export function renderMessageBox(box: HTMLElement, messages: readonly string[]): void {
  const list = box instanceof HTMLUListElement ? box : box.querySelector('ul')!;
  list.replaceChildren(...messages.map((m) => {
    const li = document.createElement('li');
    li.textContent = m;
    return li;
  }));
  box.hidden = messages.length === 0;
}
