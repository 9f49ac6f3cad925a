/** The message box of a widget: the bad inputs it refused or clamped, one list item each. */

/**
 * Show `messages` in a widget's message box (a <ul>, or a container holding one), hidden when
 * empty. Text only: a message quotes the page's input, which must never become markup.
 */
export function renderMessageBox(box: HTMLElement, messages: readonly string[], action: MessageAction | null = null): void {
  const list = box instanceof HTMLUListElement ? box : box.querySelector('ul')!;
  list.replaceChildren(
    ...messages.map((m) => {
      const li = document.createElement('li');
      li.textContent = m;
      return li;
    }),
  );
  const item = action ? [...list.children].find((li) => li.textContent === action.message) : undefined;
  if (action && item) {
    // In the message's own item, so the button sits with what it answers.
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'message-action';
    button.textContent = action.label;
    button.addEventListener('click', action.run, { once: true });
    item.append(' ', button);
  }
  box.hidden = messages.length === 0;
}

/** A button offered with the messages (the lost context's retry). */
export interface MessageAction {
  /** The message the button answers (it is placed in that message's item). */
  readonly message: string;
  readonly label: string;
  readonly run: () => void;
}
