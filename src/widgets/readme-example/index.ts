import { fromAxisAngle } from "../../math/quat";
import { buildAeroplane } from "../../scene/aeroplane";
import { toThree } from "../../scene/convert";
import { range } from "../kit/controls";
import { el } from "../kit/dom";
import { RAD_PER_DEG, showAngle, showQuat } from "../kit/format";
import { SceneWidget } from "../kit/scene-widget";

export class QuarterTurn extends SceneWidget<"axis-angle"> {
  private readonly stage = el("div", { className: "kit-stage scene-stage" });
  private readonly readout = el("p", { className: "kit-values" });
  private readonly plane = buildAeroplane();
  private readonly angle = range({
    id: `${this.widgetId}-angle`,
    label: "Angle θ",
    className: "qt-angle",
    min: -180,
    max: 180,
    step: 1,
    show: showAngle,
    onInput: (angle) => {
      this.setValues({ angle });
    },
  });

  constructor() {
    super("axis-angle");
  }

  protected setup(): void {
    this.body.append(this.angle.row, this.stage, this.readout);
    const place = () => toThree(this.q(), this.plane.quaternion);
    const options = { name: "quarter-turn", halfHeight: 2, label: "An aeroplane", beforeRender: place };
    this.addScene(this.stage, options, (view) => view.scene.add(this.plane));
  }

  protected update(): void {
    this.angle.set(this.state.angle);
    this.readout.textContent = this.describe();
    this.requestRender();
  }

  protected describe(): string {
    return `θ = ${showAngle(this.state.angle)}, q = ${showQuat(this.q())}`;
  }

  private q = () => fromAxisAngle(this.state.axis, this.state.angle * RAD_PER_DEG);
}
