/** What every 3D widget must do (support in scene-widget-suite.ts): the first five of the schema's 3D widgets. */
import { sceneWidgetSuite, THREE_D } from "./scene-widget-suite";

sceneWidgetSuite((name) => {
  const i = THREE_D.indexOf(name);
  return i >= 0 && i < 5;
});
