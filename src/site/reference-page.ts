/** Entry of the widget reference page (./reference-template.ts): the page chrome's styles. */
import './page.css';
import './reference-page.css';
