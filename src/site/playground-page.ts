/** Entry of the playground page: page chrome, the widgets it has (loaded on demand), the exercise list and ?exercise=<id>. */
import './projector';
import './page.css';
import './print.css';
import './offline';
import { EXERCISES, exerciseById } from '../widgets/playground/exercises/index';
import { defineWidgetsOnDemand } from '../widgets/on-demand';
import { installPageLinks } from './page-links';

function listExercises(): void {
  const list = document.querySelector('.exercise-list');
  if (!list) return;
  for (const e of EXERCISES) {
    const li = document.createElement('li');
    const a = document.createElement('a');
    a.href = `?exercise=${encodeURIComponent(e.id)}#exercises`;
    a.textContent = e.title;
    li.append(a);
    list.append(li);
  }
}

/** ?exercise=<id> picks the exercise of the second playground (an unknown id keeps the default). */
function applyExerciseParam(): void {
  const id = new URLSearchParams(location.search).get('exercise');
  const el = document.getElementById('exercise-playground');
  if (id && el && exerciseById(id)) el.setAttribute('exercise', id);
}

listExercises();
applyExerciseParam();
// A link's state is applied once the page's widgets are defined.
void defineWidgetsOnDemand().then(() => installPageLinks(new URL('.', location.href)));
