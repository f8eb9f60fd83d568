package org.ardusim.testing;

import org.junit.jupiter.api.extension.ConditionEvaluationResult;
import org.junit.jupiter.api.extension.ExecutionCondition;
import org.junit.jupiter.api.extension.ExtensionContext;

/** The condition behind {@link RequiresSitl}: enabled with the binary's path, disabled saying how to get one. */
public final class RequiresSitlCondition implements ExecutionCondition {
    @Override
    public ConditionEvaluationResult evaluateExecutionCondition(ExtensionContext context) {
        return Sitl.binary().map(p -> ConditionEvaluationResult.enabled("ArduCopter SITL at " + p))
                .orElseGet(() -> ConditionEvaluationResult.disabled(Sitl.SKIP_REASON));
    }
}
